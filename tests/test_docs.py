"""The code cites the project's own docs/paper.md, never a file outside the repository."""

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
OUTSIDE = ("shared" + "/docs", "paper" + "-notes")  # the notes file outside the repository


def _sources():
    for folder in ("lsan_mj", "controllers", "scripts", "tests", "docs", "models"):
        for path in (ROOT / folder).rglob("*"):
            if path.suffix in (".py", ".md", ".toml", ".xml"):
                yield path
    yield ROOT / "README.md"


def test_no_file_cites_the_notes_outside_the_repository():
    for path in _sources():
        text = path.read_text(encoding="utf-8")
        for word in OUTSIDE:
            assert word not in text, f"{path.relative_to(ROOT)} cites {word!r}"


def test_every_cited_correction_exists_in_docs_paper_md():
    paper = (ROOT / "docs" / "paper.md").read_text(encoding="utf-8")
    listed = {int(n) for n in re.findall(r"^(\d+)\. \*\*", paper, flags=re.M)}
    cited = set()
    for path in _sources():
        cited |= {int(n) for n in re.findall(r"docs/paper\.md, correction (\d+)",
                                             path.read_text(encoding="utf-8"))}
    assert cited and cited <= listed, (sorted(cited), sorted(listed))
