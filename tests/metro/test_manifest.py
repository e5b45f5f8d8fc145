"""metro.manifest: the batch manifests' rows, with the line numbers of the file."""

import pytest

from metro.errors import InputError
from metro.manifest import manifest_rows


def test_rows_with_their_file_lines_and_paths(tmp_path):
    m = tmp_path / "parts.csv"
    m.write_text('# parts of lot 7\nfile,circle\n\na.csv,"D44@0,0"\n# skipped\n/abs/b.csv,\n')
    rows = manifest_rows(m, ("file", "circle"), what="parts", error=InputError)
    assert rows == [("parts.csv line 4", {"file": str(tmp_path / "a.csv"),
                                          "circle": "D44@0,0"}),
                    ("parts.csv line 6", {"file": "/abs/b.csv"})]


@pytest.mark.parametrize(("text", "message"), [
    ("", "parts.csv line 1: empty manifest"),
    ("# only a note\ncircle\n", "parts.csv line 2: no 'file' column"),
    ("file,colour\n", "unknown column(s) 'colour'"),
    ("file\n", "parts.csv: no parts listed"),
    ("file,circle\n# x\na.csv,D44,extra\n", "parts.csv line 3: 3 cells, the header has 2"),
    ("file,circle\n,D44\n", "parts.csv line 2: no file named"),
])
def test_errors_name_the_line(tmp_path, text, message):
    m = tmp_path / "parts.csv"
    m.write_text(text)
    with pytest.raises(InputError, match=message.replace("(", r"\(").replace(")", r"\)")):
        manifest_rows(m, ("file", "circle"), what="parts", error=InputError)
