"""report.pdf of ``metro compare``, ``nesting quote`` and ``feeddrive simulate program`` (#16
item 6), and the document writer they share (``metro.report.pdf.write_pdf_document``).

The PDF's text is read back with the ``pdf_text`` fixture (tests/conftest.py: the strings
the core fonts show, one a line) and checked against the same run's JSON document: the
headline numbers the JSON gives must be in the PDF, formatted as the text output does.
"""

import json

import pytest
from click.testing import CliRunner

from feeddrive.cli import cli as feeddrive_cli
from metro.cli import cli as metro_cli
from metro.resources import data_path
from nesting.cli import cli as nesting_cli


def _run(cli, *args):
    return CliRunner().invoke(cli, [str(a) for a in args])


def _header_value(lines, key):
    return lines[lines.index(f"{key}:") + 1]


# ------------------------------------------------------------------------- metro compare

def test_compare_pdf_holds_the_side_by_side_table(tmp_path, pdf_text):
    run = tmp_path / "circle-run"
    r = _run(feeddrive_cli, "study", "circle", "--radius", "22", "--feed", "2000", "--kp",
             "2730.7", "--kpy", "4096.05", "--revolutions", "1", "--out", run)
    assert r.exit_code == 0, r.output
    out = tmp_path / "cmp"
    r = _run(metro_cli, "compare", data_path("samples/hole-d44.csv"), run / "predicted.csv",
             "--out", out, "--pdf", "--operator", "A. Smith", "--json")
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    assert sorted(p.name for p in out.iterdir()) == [
        "feature1-overlay.png", "feature1-polar.png", "overlay.png", "report.json",
        "report.md", "report.pdf"]
    pages = pdf_text(out / "report.pdf")
    lines = pages[0].splitlines()
    assert lines.count("Measured against predicted") == 1
    assert _header_value(lines, "part") == "hole-d44"
    assert _header_value(lines, "file") == "hole-d44.csv (csv, 360 points, 0 skipped)"
    assert _header_value(lines, "operator") == "A. Smith"
    assert _header_value(lines, "machine").startswith("____")  # to fill in by hand
    assert _header_value(lines, "predicted").startswith(str(run / "predicted.csv"))
    [f] = doc["features"]
    m, p, d = f["measured"], f["predicted"], f["difference"]
    # the table, 4 significant digits as the text output prints it (JSON: full precision)
    for value in (m["radius_error_um"], p["radius_error_um"], d["radius_error_um"],
                  m["ront_um"], p["ront_um"], m["ellipse"]["amplitude_um"],
                  p["ellipse"]["amplitude_um"]):
        assert f"{value:.4g}" in lines, value
    assert "radius error [µm]" in lines and "2-lobe major axis [deg]" in lines
    assert any(f"RMS {doc['alignment']['rms_um']:.4g} µm" in x for x in lines)
    assert "Result:" not in pages[0]  # no tolerance, no verdict
    assert "Signature:" in pages[0]
    assert len(pages) == 1 + 3  # then the three plots


def test_pdf_needs_out_in_every_command(tmp_path):
    hole = data_path("samples/hole-d44.csv")
    for cli, args in ((metro_cli, ["compare", hole, hole]),
                      (nesting_cli, ["quote", data_path("samples/thesis-like.dxf")]),
                      (feeddrive_cli, ["simulate", "program",
                                       data_path("samples/testpart1.nc")])):
        r = _run(cli, *args, "--pdf")
        assert r.exit_code == 2, r.output
        assert "--pdf needs --out DIR" in r.stderr and len(r.stderr.splitlines()) == 1


# ------------------------------------------------------------------------- nesting quote

def test_quote_pdf_holds_utilisation_quote_and_parts(tmp_path, pdf_text):
    out = tmp_path / "quote"
    r = _run(nesting_cli, "quote", data_path("samples/thesis-like.dxf"), "--material", "steel",
             "--thickness", "2", "--out", out, "--pdf", "--part", "JOB-17", "--json")
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    q = doc["quote"]
    text = "\n".join(pdf_text(out / "report.pdf")[:1])
    lines = text.splitlines()
    assert lines.count("Price quote") == 1 and _header_value(lines, "part") == "JOB-17"
    # the shop file is the bundled example: the header and the notes say so
    assert _header_value(lines, "shop file").startswith("EXAMPLE PRICES")
    assert any(x.startswith("EXAMPLE PRICES: the shop file holds") for x in lines)
    assert _header_value(lines, "machine") == "example 3 kW fibre laser"  # from the shop file
    assert f"{doc['utilisation_percent']:.3f} %" in lines
    assert lines[lines.index("TOTAL") + 1] == f"{q['total']} {q['currency']}"
    assert lines[lines.index("material cost") + 1] == f"{q['material_cost']} {q['currency']}"
    assert f"{q['time']['total_s'] / 60:.2f} min" in lines
    # every part's two prices, in the order of the JSON
    for part in q["parts"]:
        i = lines.index(str(part["id"]), lines.index("by cut length [EUR]"))
        assert lines[i + 1:i + 3] == [part["price_by_area"], part["price_by_cut_length"]]
    assert sorted(p.name for p in out.iterdir()) == ["plan.png", "quote.png", "report.json",
                                                     "report.md", "report.pdf"]


# ------------------------------------------------------------- feeddrive simulate program

def test_simulate_program_pdf_holds_verdict_and_feature_table(tmp_path, pdf_text):
    out = tmp_path / "run"
    r = _run(feeddrive_cli, "simulate", "program", data_path("samples/testpart1.nc"),
             "--ideal", "--tolerance-um", "10", "--out", out, "--pdf", "--json")
    assert r.exit_code == 1, r.output  # max |e| tens of µm at the corners > 10 µm
    doc = json.loads(r.stdout)
    pages = pdf_text(out / "report.pdf")
    text = "\n".join(p for p in pages if "Features of the cut" in p or "Program simulation" in p)
    lines = text.splitlines()
    assert _header_value(lines, "machine") == doc["machine"]
    assert _header_value(lines, "part") == "testpart1"
    assert "Result: FAIL" in lines
    ce = doc["simulation"]["contour_error_um"]["max_abs"]
    assert any(f"max |e| {ce:.2f} µm" in x for x in lines)
    # one table row per feature: its index, line and kind in order, then the deviation
    feats = doc["features"]
    fs = doc["feature_summary"]
    assert len(feats) == fs["n_arcs"] + fs["n_corners"] + fs["n_straights"] >= 30
    for f in feats:
        dev = f["radius_error_um"] if f["feature"] == "arc" else (
            f["deviation_um"] if f["feature"] == "corner" else f["max_deviation_um"])
        i = lines.index(str(f["index"]), lines.index("roundness [µm]"))
        while lines[i + 1:i + 3] != [str(f["line"]), f["feature"]]:
            i = lines.index(str(f["index"]), i + 1)
        expected = f"{dev:.2f}"
        assert lines[i + 4] == ("0.00" if expected == "-0.00" else expected), f
    # a straight simulated on its line deviates by round-off: 0.00, not -0.00 (#16 item 7)
    assert "-0.00" not in lines and "0.00" in lines
    assert "Signature:" in text


# ------------------------------------------------------------------ the document writer

def test_long_tables_continue_on_the_next_page(tmp_path, pdf_text):
    from metro.report.pdf import PdfTable, PdfText, write_pdf_document

    rows = [[str(k), f"{k * 0.5:.1f} ≤ 1 σ"] for k in range(150)]
    path = tmp_path / "long.pdf"
    write_pdf_document(path, title="Long", header={"part": "P"}, verdict="PASS",
                       sections=[PdfTable(title="Rows", columns=["k", "value"], rows=rows),
                                 PdfText(title="After", lines=["the end"])])
    pages = pdf_text(path)
    assert len(pages) >= 3  # 150 rows do not fit on one page
    text = "\n".join(pages).splitlines()
    # every row once, in order; the characters the core fonts lack are spelled out
    assert [x for x in text if x.endswith("<= 1 sigma")] == [r[1].replace("≤", "<=").replace(
        "σ", "sigma") for r in rows]
    assert "Long (continued, page 2)" in pages[1]
    assert text.index("the end") > text.index("74.5 <= 1 sigma")
    assert "Result: PASS" in pages[0] and "Signature:" in pages[-1]


def test_failed_write_leaves_no_file(tmp_path):
    import matplotlib.pyplot as plt

    from metro.report.pdf import PdfText, write_pdf_document

    class Boom(Exception):
        pass

    fig = plt.figure()
    fig.savefig = lambda *a, **k: (_ for _ in ()).throw(Boom())
    path = tmp_path / "r.pdf"
    with pytest.raises(Boom):
        write_pdf_document(path, title="T", header={}, sections=[PdfText(title="x")],
                           figures=[fig])
    assert list(tmp_path.iterdir()) == []


def test_table_rows_must_match_the_columns():
    from metro.report.pdf import PdfTable

    with pytest.raises(ValueError, match="every row needs 2 cells"):
        PdfTable(title="t", columns=["a", "b"], rows=[["1"]])
