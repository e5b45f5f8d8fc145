"""Every fenced ```python block of README.md and docs/guide/*.md runs as written.

Each block is written to a file and run by a fresh interpreter (``python snippet.py``, so a
process executor that spawns re-imports it as a real script would be) in a temporary
folder. A block that names files of the clone (``data/samples/...``) is marked, on the line
before its fence, with

    <!-- snippet: root -->

and then runs in a temporary folder that looks like the root of the clone (``data/``
linked in, nothing written into the repository). ``after: COMMAND`` (repeatable,
separated by ``;``) runs a command of the guide first in the same folder, e.g. the
``feeddrive study circle --out ...`` whose ``predicted.csv`` the block reads. A block that
is not meant to run is fenced as ```text (output) or ```pycon (an interactive session).

Every shell example (```bash/```sh lines, ```console lines after ``$ ``) runs too, as a user
runs it after cloning: each block in its own temporary folder that looks like the clone's
root (its top-level entries linked in), one ``bash -c`` per command, in order. A command
exits 0 unless its comment says ``# exit N``, or the example shows the code (``echo $?``
after it, or ``; echo $?`` on its line). A block that cannot run here (it installs packages,
starts a cluster, rewrites the repository, runs the benchmarks or names your own files) is
marked ``<!-- snippet: skip: WHY -->``.
"""

from __future__ import annotations

import os
import re
import shlex
import subprocess
import sys
from dataclasses import dataclass, field
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
DOCS = [ROOT / "README.md", *sorted((ROOT / "docs" / "guide").glob("*.md"))]
PYTHON_FENCES = ("python", "py", "python3")
# what a fence may say; anything else (or nothing) is a mistake that hides a block from this test
KNOWN_FENCES = {*PYTHON_FENCES, "pycon", "text", "console", "bash", "sh", "toml", "json", "csv",
                "ini", "yaml", "gcode", "ngc", "dxf"}
_FENCE = re.compile(r"^(\s*)(`{3,}|~{3,})\s*([\w+-]*)")
_MARK = re.compile(r"^\s*<!--\s*snippet:(.*?)-->\s*$")
TIMEOUT_S = 600


@dataclass
class Snippet:
    path: Path
    line: int  # 1-based line of the opening fence
    language: str
    code: str
    root: bool = False
    after: list[str] = field(default_factory=list)
    skip: str | None = None

    @property
    def name(self) -> str:
        return f"{self.path.relative_to(ROOT)}:{self.line}"


def _parse_mark(text: str, snippet: Snippet) -> None:
    for part in filter(None, (p.strip() for p in text.split(";"))):
        if part == "root":
            snippet.root = True
        elif part.startswith("after:"):
            snippet.after.append(part[len("after:"):].strip())
        elif part.startswith("skip:") and part[len("skip:"):].strip():
            snippet.skip = part[len("skip:"):].strip()
        else:
            raise ValueError(f"{snippet.name}: unknown snippet mark {part!r} "
                             "(expected 'root', 'after: COMMAND' or 'skip: WHY')")


def fenced_blocks(path: Path) -> list[Snippet]:
    """Every fenced block of ``path`` (any language), with its marks."""
    lines = path.read_text(encoding="utf-8").splitlines()
    out, i = [], 0
    while i < len(lines):
        m = _FENCE.match(lines[i])
        if not m:
            i += 1
            continue
        indent, fence, language = m.groups()
        body, j = [], i + 1
        while j < len(lines) and not lines[j].strip().startswith(fence):
            line = lines[j]
            body.append(line[len(indent):] if line.startswith(indent) else line.lstrip())
            j += 1
        snippet = Snippet(path=path, line=i + 1, language=language.lower(),
                          code="\n".join(body) + "\n")
        k = i - 1
        while k >= 0 and _MARK.match(lines[k]):
            _parse_mark(_MARK.match(lines[k]).group(1), snippet)
            k -= 1
        out.append(snippet)
        i = j + 1
    return out


def python_snippets() -> list[Snippet]:
    return [s for p in DOCS for s in fenced_blocks(p) if s.language in PYTHON_FENCES]


def _console_script(word: str) -> str:
    """The console script ``word`` of this interpreter's environment (``metro``, ...)."""
    candidate = Path(sys.executable).parent / word
    return str(candidate) if candidate.exists() else word


def _prepare(snippet: Snippet, folder: Path) -> None:
    if snippet.root:
        (folder / "data").symlink_to(ROOT / "data", target_is_directory=True)
    for command in snippet.after:
        argv = shlex.split(command)
        argv[0] = _console_script(argv[0])
        proc = subprocess.run(argv, cwd=folder, capture_output=True, text=True,
                              timeout=TIMEOUT_S, check=False, env=_env())
        assert proc.returncode == 0, (f"{snippet.name}: 'after: {command}' exited "
                                      f"{proc.returncode}\n{proc.stderr}")


def _env() -> dict[str, str]:
    env = dict(os.environ)
    env["MPLBACKEND"] = "Agg"
    env.pop("PYTHONPATH", None)
    return env


SNIPPETS = python_snippets()


def test_snippets_are_found():
    # the guides hold python blocks; an empty list would make the test below vacuous
    assert len(SNIPPETS) >= 5


@pytest.mark.parametrize("path", DOCS, ids=lambda p: str(p.relative_to(ROOT)))
def test_every_fence_names_a_known_language(path):
    # a bare ``` or a typo (```pyhton) would hide a Python block from the run below
    for block in fenced_blocks(path):
        assert block.language in KNOWN_FENCES, (
            f"{block.name}: fence language {block.language!r}; use python (runs in the test), "
            "pycon or text (does not run), console/bash (shell)")


@pytest.mark.parametrize("snippet", SNIPPETS, ids=lambda s: s.name)
def test_python_snippet_runs_as_written(snippet, tmp_path):
    if snippet.skip:
        pytest.skip(snippet.skip)
    _prepare(snippet, tmp_path)
    script = tmp_path / "snippet.py"
    script.write_text(snippet.code, encoding="utf-8")
    proc = subprocess.run([sys.executable, script.name], cwd=tmp_path, capture_output=True,
                          text=True, timeout=TIMEOUT_S, check=False, env=_env())
    assert proc.returncode == 0, (
        f"{snippet.name} exited {proc.returncode} run in "
        f"{'a copy of the clone root' if snippet.root else 'an empty folder'}:\n{proc.stderr}")


# ----------------------------------------------------- what the project cites is shipped (#16)

THESIS_AUTHOR = "Tîrnovean"
THESIS_TITLE = ("Research Paper Regarding the Improvement of Laser Cutting Technological "
                "Equipment with Numerical Control used in automotive")
INSTITUTION = '"Lucian Blaga" University of Sibiu'
_SKIP_DIRS = {".git", "__pycache__", ".ipynb_checkpoints", "laserkit.egg-info", "build", "dist"}
_TEXT_SUFFIXES = {".py", ".md", ".csv", ".toml", ".cff", ".txt", ".ipynb", ".cfg", ".nc", ""}


def _repository_text_files():
    for path in ROOT.rglob("*"):
        if any(part in _SKIP_DIRS or part.startswith(".venv") for part in
               path.relative_to(ROOT).parts) or not path.is_file():
            continue
        if path.suffix in _TEXT_SUFFIXES and path.stat().st_size < 2_000_000:
            yield path


def test_no_reference_to_a_file_the_repository_does_not_have():
    # bug (#16 item 5): code, guides, tests and the circle study's output cited THESIS.md,
    # a file outside the repository; the digest ships as docs/thesis.md
    offenders = []
    for path in _repository_text_files():
        if path.name == Path(__file__).name and path.parent.name == "tests":
            continue  # this test names the file it looks for
        text = path.read_text(encoding="utf-8", errors="replace")
        offenders += [f"{path.relative_to(ROOT)}:{n}" for n, line in
                      enumerate(text.splitlines(), 1) if "THESIS.md" in line]
    assert offenders == []


def test_thesis_digest_is_shipped_and_says_what_it_digests():
    text = (ROOT / "docs" / "thesis.md").read_text(encoding="utf-8")
    for needle in (THESIS_AUTHOR, THESIS_TITLE, INSTITUTION, "PhD thesis",
                   "Numbers the text gives", "Reading of the units", "about 7.2 um"):
        assert needle in " ".join(text.split()), needle


def test_circle_study_output_cites_the_shipped_digest():
    from click.testing import CliRunner

    from feeddrive.cli import cli

    res = CliRunner().invoke(cli, ["study", "circle", "--kp", "2730.7", "--ideal",
                                   "--revolutions", "1"])
    assert res.exit_code == 0, res.output
    assert "docs/thesis.md" in res.stdout and "THESIS.md" not in res.stdout
    assert (ROOT / "docs" / "thesis.md").is_file()


def test_citation_cff():
    text = (ROOT / "CITATION.cff").read_text(encoding="utf-8")
    assert text.startswith("cff-version: 1.2.0\n")
    for needle in ('title: "laserkit', 'name: "laserkit developers"', "license: MIT",
                   "type: thesis", "thesis-type:", THESIS_AUTHOR, THESIS_TITLE,
                   "Lucian Blaga"):
        assert needle in text, needle
    yaml = pytest.importorskip("yaml")  # the structure, where PyYAML is installed
    doc = yaml.safe_load(text)
    version = re.search(r'^version = "([^"]+)"', (ROOT / "pyproject.toml").read_text(),
                        re.M).group(1)
    assert doc["version"] == version and doc["type"] == "software"
    [thesis] = [r for r in doc["references"] if r["type"] == "thesis"]
    assert thesis["authors"][0] == {"family-names": THESIS_AUTHOR, "given-names": "Mircea Sorin"}
    assert thesis["institution"]["name"].startswith('"Lucian Blaga" University of Sibiu')
    assert doc["preferred-citation"]["type"] == "software"


def test_license_is_the_mit_licence_pyproject_names():
    text = (ROOT / "LICENSE").read_text(encoding="utf-8")
    assert 'license = { text = "MIT" }' in (ROOT / "pyproject.toml").read_text()
    assert text.startswith("MIT License\n\nCopyright (c) ")
    assert "laserkit developers" in text.splitlines()[2]
    assert "THE SOFTWARE IS PROVIDED \"AS IS\", WITHOUT WARRANTY OF ANY KIND" in text


def test_readme_has_a_citing_section():
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    assert "\n## Citing\n" in text
    section = text.split("\n## Citing\n", 1)[1].split("\n## ", 1)[0]
    for needle in ("CITATION.cff", "docs/thesis.md", THESIS_AUTHOR, "LICENSE"):
        assert needle in section, needle


# ------------------------------------------------ every example writes its own output (#16)

_OUTPUT = re.compile(r"(?:--out|--csv)[ =]+([^\s`'\"]+)")


def _shell_lines(snippet: Snippet) -> list[str]:
    if snippet.language in ("bash", "sh"):
        return snippet.code.splitlines()
    if snippet.language == "console":
        return [line[2:] for line in snippet.code.splitlines() if line.startswith("$ ")]
    return []


def test_every_example_has_its_own_output():
    # bug (#16 item 10): examples in README and guides reused `rep`, `run`, `tp1`, so
    # running them one after the other failed with "exists; pass --overwrite" or mixed
    # reports. A placeholder (DIR) is no example.
    seen: dict[str, str] = {}
    clashes = []
    for path in DOCS:
        for block in fenced_blocks(path):
            for line in _shell_lines(block):
                for target in _OUTPUT.findall(line.split(" #")[0]):
                    name = target.rstrip("/")
                    if name.isupper():
                        continue
                    where = f"{block.name}: {line.strip()}"
                    if name in seen:
                        clashes.append(f"{name!r}: {seen[name]}  AND  {where}")
                    seen.setdefault(name, where)
    assert clashes == []
    assert len(seen) >= 15  # the examples were found


# ------------------------------------------ every shell example runs after cloning (#16)

SHELL_FENCES = ("bash", "sh", "console")
_EXIT = re.compile(r"#.*?\bexit (\d+)\b")


@dataclass
class ShellCommand:
    line: int  # 1-based line in the document
    text: str  # as bash runs it (continuation lines joined)
    shown: list[str]  # the output lines the example shows after it (console blocks)


def _complete(text: str) -> bool:
    if text.endswith("\\"):
        return False
    try:
        shlex.split(text, comments=True)
    except ValueError:  # an open quote: the command goes on on the next line
        return False
    return True


def shell_commands(snippet: Snippet) -> list[ShellCommand]:
    """The commands of a shell block, each with the output lines shown after it."""
    out: list[ShellCommand] = []
    lines = snippet.code.splitlines()
    i = 0
    while i < len(lines):
        line = lines[i]
        start = line[2:] if snippet.language == "console" and line.startswith("$ ") else (
            line if snippet.language != "console" else None)
        if start is None or not start.strip() or start.lstrip().startswith("#"):
            if start is None and out:
                out[-1].shown.append(line)
            i += 1
            continue
        text, first = start, i
        while not _complete(text) and i + 1 < len(lines):
            i += 1
            text += "\n" + lines[i]
        out.append(ShellCommand(line=snippet.line + 1 + first, text=text, shown=[]))
        i += 1
    return out


def expected_exit(cmd: ShellCommand, following: ShellCommand | None) -> int:
    """0, or what the example says: ``# exit N``, or the code ``echo $?`` shows after it."""
    if following is not None and following.text.strip() == "echo $?" and following.shown:
        return int(following.shown[0])
    m = _EXIT.search(cmd.text)
    return int(m.group(1)) if m else 0


def shell_snippets() -> list[Snippet]:
    return [s for p in DOCS for s in fenced_blocks(p) if s.language in SHELL_FENCES]


SHELL_SNIPPETS = shell_snippets()


def _clone_root(folder: Path) -> None:
    """``folder`` as the root of a fresh clone: the repository's top-level entries linked in
    (outputs go into ``folder`` itself, nothing into the repository)."""
    for entry in ROOT.iterdir():
        if entry.name.startswith(".") or entry.name in _SKIP_DIRS or entry.suffix == ".egg-info":
            continue
        (folder / entry.name).symlink_to(entry, target_is_directory=entry.is_dir())


def test_shell_examples_are_found():
    commands = [c for s in SHELL_SNIPPETS if not s.skip for c in shell_commands(s)]
    assert len(commands) >= 80
    # continuation lines belong to their command
    [tune] = [c for c in commands if "--ff-range 0 0 \\" in c.text]
    assert tune.text.endswith("| jq '.recommended.x.kv_per_s, .constraints.binding'")


@pytest.mark.parametrize("snippet", SHELL_SNIPPETS, ids=lambda s: s.name)
def test_shell_example_runs_as_written(snippet, tmp_path):
    if snippet.skip:
        pytest.skip(snippet.skip)
    _clone_root(tmp_path)
    env = _env()
    env["PATH"] = f"{Path(sys.executable).parent}{os.pathsep}{env.get('PATH', '')}"
    commands = shell_commands(snippet)
    for k, cmd in enumerate(commands):
        if cmd.text.strip() == "echo $?":
            continue  # checked as the exit code of the command before it
        following = commands[k + 1] if k + 1 < len(commands) else None
        proc = subprocess.run(["bash", "-c", cmd.text], cwd=tmp_path, capture_output=True,
                              text=True, timeout=TIMEOUT_S, check=False, env=env)
        where = f"{snippet.path.relative_to(ROOT)}:{cmd.line}: {cmd.text}"
        if cmd.text.rstrip().endswith("; echo $?") and cmd.shown:
            shown = [x for x in cmd.shown if x.strip() and x.strip() != "..."]
            assert proc.stdout.split()[-1:] == shown[-1:], f"{where}\n{proc.stderr}"
            continue
        want = expected_exit(cmd, following)
        assert proc.returncode == want, (f"{where}\nexited {proc.returncode}, the example "
                                         f"says {want}\n{proc.stderr[-3000:]}")
