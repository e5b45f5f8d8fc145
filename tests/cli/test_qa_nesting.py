"""QA regressions for the ``nesting`` CLI: one test per bug found while using it as a user would.

Each test names the bug it guards against. Plans are generated from exact geometry
(:mod:`nesting.samples`) or written inline.
"""

import pytest
from click.testing import CliRunner

from nesting.cli import cli
from nesting.samples import thesis_like_plan, write_dxf


def run(*args):
    return CliRunner().invoke(cli, [str(a) for a in args])


@pytest.fixture(scope="module")
def plan_dxf(tmp_path_factory):
    path = tmp_path_factory.mktemp("qa-plans") / "plan.dxf"
    write_dxf(thesis_like_plan(), path)
    return path


def test_batch_glob_leaves_out_non_plan_files(tmp_path, plan_dxf):
    # bug: `nesting batch 'dir/*'` over a folder holding a CSV or notes aborted the whole
    # batch with a usage error (exit 2) instead of analysing the plans it matched
    (tmp_path / "plan.dxf").write_bytes(plan_dxf.read_bytes())
    (tmp_path / "notes.txt").write_text("not a plan\n")
    res = run("batch", f"{tmp_path}/*", "--no-remnant")
    assert res.exit_code == 0, res.stderr
    rows = res.stdout.strip().splitlines()
    assert len(rows) == 2 and rows[1].startswith(f"{tmp_path / 'plan.dxf'},ok,")


def test_batch_missing_folder_is_an_input_error(tmp_path):
    res = run("batch", tmp_path / "nothere")
    assert res.exit_code == 3
    assert res.stderr == f"nesting: error: {tmp_path / 'nothere'}: no such file or folder\n"


@pytest.mark.parametrize("command", ["analyze", "quote"])
def test_folder_as_plan_is_an_input_error(tmp_path, command):
    # bug: a folder given as PLAN exited 2 with click's usage message (a missing file
    # exited 3): both are input errors, one line
    folder = tmp_path / "plans.dxf"
    folder.mkdir()
    res = run(command, folder)
    assert res.exit_code == 3
    assert res.stderr == f"nesting: error: {folder}: is a folder; expected a file\n"


def test_outputs_checked_before_the_work(tmp_path, plan_dxf):
    # bug: `nesting batch --csv missing/s.csv` analysed every plan, then failed with the
    # temporary file's name; `analyze/quote --out EXISTING` refused only after the work
    res = run("batch", plan_dxf, "--csv", tmp_path / "no" / "s.csv")
    assert res.exit_code == 2 and ".tmp" not in res.stderr
    assert f"cannot write --csv {tmp_path / 'no' / 's.csv'}: folder" in res.stderr
    (tmp_path / "rep").mkdir()
    for command in ("analyze", "quote"):
        res = run(command, plan_dxf, "--out", tmp_path / "rep")
        assert res.exit_code == 2 and "exists; pass --overwrite" in res.stderr
        assert res.stdout == ""  # nothing was analysed


def test_pixel_limit_message_names_the_option(tmp_path):
    # bug: the refusal told a CLI user to "raise max_pixels" (the library's keyword); the
    # option is --max-pixels. The header alone is read: a 1e10-pixel PNG costs nothing.
    import struct
    import zlib

    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data
                + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))

    f = tmp_path / "huge.png"
    f.write_bytes(b"\x89PNG\r\n\x1a\n"
                  + chunk(b"IHDR", struct.pack(">IIBBBBB", 100000, 100000, 8, 0, 0, 0, 0))
                  + chunk(b"IDAT", zlib.compress(b"\x00" * 100)) + chunk(b"IEND", b""))
    res = run("analyze", f, "--px-per-mm", "1", "--max-pixels", "1000000")
    assert res.exit_code == 3
    assert res.stderr == (f"nesting: error: {f}: image is 100000x100000 = 10000000000 "
                          "pixels, more than the limit of 1000000; downscale it or raise the "
                          "limit (--max-pixels)\n")


@pytest.mark.parametrize("suffix", [".jpg", ".png"])
def test_decoder_messages_are_ours(tmp_path, suffix):
    # issue #18: libjpeg/libpng printed their own lines on stderr ("Corrupt JPEG data",
    # "libpng error"); a flipped byte must be named by one line of ours
    import subprocess
    import sys

    import cv2

    from metro.resources import data_path

    img = cv2.imread(str(data_path("samples/thesis-plan.png")), cv2.IMREAD_UNCHANGED)
    path = tmp_path / f"plan{suffix}"
    assert cv2.imwrite(str(path), img)
    data = bytearray(path.read_bytes())
    pos = len(data) - 10 if suffix == ".jpg" else data.find(b"IDAT") + 200
    data[pos] ^= 0xFF
    path.write_bytes(bytes(data))
    from pathlib import Path

    exe = Path(sys.executable).with_name("nesting")
    res = subprocess.run([str(exe), "analyze", str(path),
                          "--px-per-mm", "1.5"], capture_output=True, text=True, timeout=120)
    lines = res.stderr.splitlines()
    assert lines and all(line.startswith("nesting:") for line in lines), res.stderr
    named = [line for line in lines if str(path) in line and "decod" in line]
    assert named, res.stderr
    assert res.returncode in (0, 3)
