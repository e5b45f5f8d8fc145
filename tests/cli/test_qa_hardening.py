"""QA regressions of issue #18 ("Hardening") that need real processes: concurrent runs into
one ``--out`` and SIGTERM in the middle of a run. Each test names the bug it guards against.
"""

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SAMPLES = ROOT / "data" / "samples"


def _start(*args, cwd):
    env = {**os.environ, "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1"}
    return subprocess.Popen([sys.executable, "-m", *map(str, args)], cwd=cwd, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def test_concurrent_runs_into_one_out_do_not_replace_each_other(tmp_path):
    # bug: both runs passed the existence check at the start and both exited 0, the second
    # rename replacing the first report without --overwrite
    out = tmp_path / "rep"
    procs = [_start("metro", "report", SAMPLES / "hole-d44.csv", "--out", out, cwd=tmp_path)
             for _ in range(2)]
    results = [(p.wait(timeout=120), *p.communicate()) for p in procs]
    codes = sorted(rc for rc, _, _ in results)
    assert codes == [0, 2], results
    loser = next(err for rc, _, err in results if rc == 2)
    assert len(loser.strip().splitlines()) == 1 and "--overwrite" in loser, loser
    assert str(out) in loser
    assert "Traceback" not in "".join(err for _, _, err in results)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["rep"]  # no temporary left
    assert (out / "report.json").is_file() and (out / "report.md").is_file()


@pytest.mark.skipif(not hasattr(signal, "SIGTERM") or os.name != "posix", reason="POSIX signals")
def test_sigterm_mid_run_leaves_no_temporary_folder(tmp_path):
    # bug: SIGTERM (timeout, CI, docker stop) killed the run with the hidden .X.XXXX.tmp/
    # report folder left behind; it is now handled like Ctrl-C: cleaned up, exit 143
    proc = _start("feeddrive", "validate", "thesis", "--out", tmp_path / "X", cwd=tmp_path)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and proc.poll() is None:
        if any(p.name.startswith(".X.") for p in tmp_path.iterdir()):
            break
        time.sleep(0.02)
    assert proc.poll() is None, proc.communicate()
    time.sleep(0.3)  # well inside the writing of the plots
    proc.send_signal(signal.SIGTERM)
    rc = proc.wait(timeout=60)
    _, err = proc.communicate()
    assert rc == 143, err
    assert err.strip().splitlines()[-1] == "feeddrive: terminated", err
    assert "Traceback" not in err
    assert list(tmp_path.iterdir()) == []


# ----------------------------------------------------------------------------- readers

def _fifo(tmp_path, name):
    path = tmp_path / name
    os.mkfifo(path)
    return path


@pytest.mark.parametrize("kind", ["fifo", "dev-zero", "folder"])
def test_toml_loaders_refuse_what_is_not_a_regular_file(tmp_path, kind):
    # bug (#18): the preset and shop loaders blocked on a FIFO and read /dev/zero forever
    from feeddrive.errors import InputError as FeedInputError
    from feeddrive.machine.params import load_machine
    from nesting.errors import InputError as NestInputError
    from nesting.quote import load_shop_config

    for loader, error, name in ((load_machine, FeedInputError, "m.toml"),
                                (load_shop_config, NestInputError, "shop.toml")):
        path = {"fifo": lambda n=name: _fifo(tmp_path, n), "dev-zero": lambda: Path("/dev/zero"),
                "folder": lambda n=name: (tmp_path / n).mkdir() or tmp_path / n}[kind]()
        with pytest.raises(error, match="not a regular file") as info:
            loader(path)
        assert path.name in str(info.value)


def test_toml_loaders_cap_the_bytes_read(tmp_path, monkeypatch):
    import feeddrive.machine.params as params
    import nesting.quote as quote
    from feeddrive.errors import InputError as FeedInputError
    from nesting.errors import InputError as NestInputError

    monkeypatch.setattr(params, "MAX_TOML_BYTES", 100)
    monkeypatch.setattr(quote, "MAX_TOML_BYTES", 100)
    with pytest.raises(FeedInputError, match="more than the limit of 100 bytes"):
        params.load_machine(ROOT / "data" / "machines" / "mazak-stx48.toml")
    with pytest.raises(NestInputError, match="more than the limit of 100 bytes"):
        quote.load_shop_config(SAMPLES / "shop-example.toml")


def _shop(tmp_path, old, new, *, encoding="utf-8"):
    text = (SAMPLES / "shop-example.toml").read_text(encoding="utf-8")
    assert old in text
    path = tmp_path / "shop.toml"
    path.write_bytes(text.replace(old, new).encode(encoding))
    return path


@pytest.mark.parametrize(("old", "new", "message"), [
    ('name = "S235 mild steel"', 'name = "S235 Baustahl gewöhnlich"', "not UTF-8"),
    ('rate_per_hour = "95.00"', 'rate_per_hour = "1e999999"', "rate_per_hour: expected"),
    ('rate_per_hour = "95.00"', 'rate_per_hour = 1e999999', "rate_per_hour: expected"),
    ('setup_cost = "25.00"', 'setup_cost = "1e-999999"', "setup_cost: expected"),
    ("speed_mm_min = 9000.0", "speed_mm_min = 1e-308", "speed_mm_min: expected"),
    ("rapid_speed_mm_min = 60000.0", "rapid_speed_mm_min = 1e308",
     "rapid_speed_mm_min: expected"),
    ("pierce_s = 0.2", "pierce_s = 1e300", "pierce_s: expected"),
])
def test_damaged_shop_files_give_a_clear_exit_3(tmp_path, old, new, message):
    # bug (#18): a Latin-1 shop file raised UnicodeDecodeError, money 1e999999 and a speed of
    # 1e-308 decimal.InvalidOperation / Overflow (exit 70)
    from click.testing import CliRunner

    from nesting.cli import cli
    from nesting.samples import thesis_like_plan, write_dxf

    shop = _shop(tmp_path, old, new, encoding="latin-1" if "ö" in new else "utf-8")
    plan = tmp_path / "plan.dxf"
    write_dxf(thesis_like_plan(), plan)
    res = CliRunner().invoke(cli, ["quote", str(plan), "--config", str(shop), "--json"])
    assert res.exit_code == 3, (res.stdout, res.stderr)
    assert message in res.stderr and "shop.toml" in res.stderr
    assert len(res.stderr.strip().splitlines()) == 1 and res.stdout == ""


def test_a_latin1_preset_is_a_clear_exit_3(tmp_path):
    from feeddrive.errors import InputError as FeedInputError
    from feeddrive.machine.params import load_machine

    text = (ROOT / "data" / "machines" / "mazak-stx48.toml").read_text(encoding="utf-8")
    path = tmp_path / "m.toml"
    path.write_bytes(("# Maschine für Blech\n" + text).encode("latin-1", "replace"))
    with pytest.raises(FeedInputError, match="m.toml: not UTF-8"):
        load_machine(path)


def test_metro_compare_refuses_damaged_predicted_files(tmp_path):
    # bug (#18): metro compare took a truncated predicted.csv, time going backwards and a
    # segment index of 99999 as they came
    from click.testing import CliRunner

    from metro.cli import cli
    from metro.io.predicted import COLUMNS

    rows = [f"{i * 1e-3:.6f},{i},0,{i},0,0,0,1" for i in range(10)]
    cases = {"truncated": ("\n".join(rows)[:-3], "line 11: the last row does not end"),
             "backwards": ("\n".join(rows[:5] + [rows[2]] + rows[6:]) + "\n", "line 7: t goes"),
             "segment": ("\n".join(rows[:4] + [rows[4].replace(",0,0,1", ",99999,0,1")]
                                   + rows[5:]) + "\n", "line 6: segment leaps")}
    for name, (body, message) in cases.items():
        pred = tmp_path / f"{name}.csv"
        pred.write_text(",".join(COLUMNS) + "\n" + body)
        res = CliRunner().invoke(cli, ["compare", str(SAMPLES / "hole-d44.csv"), str(pred)])
        assert res.exit_code == 3, (name, res.stderr)
        assert f"{name}.csv {message}" in res.stderr, res.stderr
