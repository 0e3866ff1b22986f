"""The documentation runs: README's `python -c "import ridesim; ..."` lines and docs/examples/*.py.

Each README example must exit 0 and print what the README shows under it: the same words, and
every number within README_RTOL (relative) or README_ATOL of the one shown, so a figure the
README quotes is regenerated whenever the model moves it.
"""
from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text()
EXAMPLES = sorted((ROOT / "docs" / "examples").glob("*.py"))
# a ```bash block holding one `python -c "..."` line, then the ``` block of what it prints
_PY_C = re.compile(r'```bash\npython -c "(import ridesim;[^\n]*)"\n```\n\n```\n(.*?)```', re.S)
_NUMBER = re.compile(r"[-+]?\d+\.?\d*(?:[eE][-+]?\d+)?")
README_RTOL, README_ATOL = 0.005, 1e-4  # the README prints 4 decimals; runs repeat to ~1e-9 across machines


def _env():
    return dict(os.environ, MPLBACKEND="Agg")


def test_readme_has_python_examples():
    assert len(_PY_C.findall(README)) >= 3
    for doc in ("docs/conventions.md", "docs/api.md"):
        assert doc in README and (ROOT / doc).is_file()
    assert "DESIGN.md" not in README  # a file a user of the repository does not have


def test_no_file_cites_a_design_note_the_repository_does_not_hold():
    """Docstrings and docs cite docs/conventions.md, not the developers' DESIGN.md."""
    cited = [str(p.relative_to(ROOT)) for folder in ("src", "tests", "tools", "docs") for p in (ROOT / folder).rglob("*")
             if p.suffix in (".py", ".md", ".toml") and p.name != "test_docs.py" and "DESIGN.md" in p.read_text()]
    assert cited == []


@pytest.mark.parametrize("code,shown", _PY_C.findall(README), ids=lambda s: s[15:60] if "ridesim" in s else "")
def test_readme_python_example_runs(code, shown, tmp_path):
    r = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=_env(), capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 0, r.stderr
    assert len(r.stdout.strip().splitlines()) == len(shown.strip().splitlines()), (r.stdout, shown)
    assert _NUMBER.sub("#", r.stdout).split() == _NUMBER.sub("#", shown).split(), (r.stdout, shown)
    got, want = (np.array([float(x) for x in _NUMBER.findall(t)]) for t in (r.stdout, shown))
    np.testing.assert_allclose(got, want, rtol=README_RTOL, atol=README_ATOL, err_msg=r.stdout)
    assert list(tmp_path.iterdir()) == []  # an example leaves no files behind


@pytest.mark.parametrize("script", EXAMPLES, ids=lambda p: p.name)
def test_example_script_runs(script, tmp_path):
    r = subprocess.run([sys.executable, str(script), str(tmp_path)], cwd=tmp_path, env=_env(),
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip()
    written = {p.name for p in tmp_path.iterdir()}
    named = set(re.findall(r"writes ([\w., ]+) there", script.read_text())[0].replace(" and ", ", ").split(", "))
    assert named <= written, (named, written)


def test_vehicle_file_reference_is_generated_from_the_schema():
    """docs/vehicle-file.md is what `python tools/vehicle_file_doc.py` writes from the declared keys,
    it names every key the exporter writes, and the docs link it."""
    from ridesim.vehicle import reader, reference

    page = (ROOT / reference.PAGE).read_text()
    assert page == reference.markdown(), "run: PYTHONPATH=src python tools/vehicle_file_doc.py"

    def keys(d):
        for k, v in d.items():
            yield k
            for t in (v if isinstance(v, list) and v and isinstance(v[0], dict) else [v]):
                if isinstance(t, dict) and k not in ("tir", "nodes"):  # .tir keys: docs/tyre-files.md
                    yield from keys(t)

    exported = set(keys(reader.load().to_dict())) - {"front", "rear"} - set(reader.SENSOR_NAMES)
    assert {k for k in exported if f"| `{k}` |" not in page} == set()
    assert "(vehicle-file.md)" in (ROOT / "docs" / "vehicle-files.md").read_text()
    assert "vehicle-file.md" in (ROOT / "mkdocs.yml").read_text()
