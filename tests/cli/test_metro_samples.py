"""``metro samples`` (list) and ``metro samples copy DIR`` (#16 item 8): an installed user
gets the files the README's examples name."""

from __future__ import annotations

import json

from click.testing import CliRunner

from metro.cli import cli
from metro.resources import data_path


def run(*args):
    return CliRunner().invoke(cli, ["samples", *map(str, args)])


def test_list_names_the_bundled_samples():
    res = run("--json")
    assert res.exit_code == 0, res.stderr
    doc = json.loads(res.stdout)
    assert doc["schema"] == "metro.samples/1"
    names = {r["name"] for r in doc["samples"]}
    assert {"hole-d44.csv", "thesis-like.dxf", "shop-example.toml", "testpart1.nc"} <= names
    text = run()
    assert text.exit_code == 0 and "hole-d44.csv" in text.stdout
    assert run("list").stdout == text.stdout


def test_copy_writes_every_sample_and_refuses_to_overwrite(tmp_path):
    target = tmp_path / "data" / "samples"
    res = run("copy", target, "--json")
    assert res.exit_code == 0, res.stderr
    doc = json.loads(res.stdout)
    assert len(doc["files"]) >= 10 and doc["replaced"] == []
    copied = target / "hole-d44.csv"
    assert copied.read_bytes() == data_path("samples/hole-d44.csv").read_bytes()
    assert not [p for p in target.iterdir() if p.name.startswith(".")]  # no temporaries left
    copied.write_text("mine\n", encoding="utf-8")
    again = run("copy", target)
    assert again.exit_code == 2 and "pass --overwrite" in again.stderr
    assert copied.read_text(encoding="utf-8") == "mine\n"  # refused before copying anything
    forced = run("copy", target, "--overwrite")
    assert forced.exit_code == 0, forced.stderr
    assert copied.read_bytes() == data_path("samples/hole-d44.csv").read_bytes()


def test_readme_example_runs_on_the_copy(tmp_path):
    target = tmp_path / "data" / "samples"
    assert run("copy", target).exit_code == 0
    res = CliRunner().invoke(cli, ["fit", str(target / "hole-d44.csv"), "--method", "mzci",
                                   "--json"])
    assert res.exit_code == 0, res.stderr
    assert json.loads(res.stdout)["schema"].startswith("metro.")


def test_copy_into_a_file_is_a_usage_error(tmp_path):
    f = tmp_path / "file"
    f.write_text("x", encoding="utf-8")
    assert run("copy", f).exit_code == 2
