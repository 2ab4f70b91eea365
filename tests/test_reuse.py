"""What others need to reuse and cite the repository: the locks, the citation file, the licence."""

import re

import pytest
import yaml

from studies.paths import ROOT

LOCKS = [ROOT / "environment.lock"] + sorted((ROOT / "locks").glob("*.lock"))
PIN = re.compile(r"^([A-Za-z0-9_.\-]+)==(\S+?)\s*\\?$", re.M)


def direct_dependencies():
    names = []
    for line in (ROOT / "requirements.in").read_text().splitlines():
        line = line.split("#")[0].strip()
        if line:
            names.append(re.split(r"[<>=!~\[ ;]", line)[0].lower())
    return names


def pins(path):
    return {name.lower(): version for name, version in PIN.findall(path.read_text())}


def test_there_is_a_lock_for_each_python_and_platform():
    names = {p.name for p in LOCKS}
    assert "environment.lock" in names  # CPython 3.11, Linux x86_64: the reference
    for v in ("3.12", "3.13"):
        assert f"py{v}-linux-x86_64.lock" in names
    for v in ("3.11", "3.12", "3.13"):
        assert f"py{v}-macos-arm64.lock" in names


@pytest.mark.parametrize("lock", LOCKS, ids=lambda p: p.name)
def test_every_lock_pins_every_package_with_hashes_and_names_its_target(lock):
    text = lock.read_text()
    assert re.search(r"^# Target: CPython 3\.1[1-3] on \S+", text, re.M)
    blocks = re.split(r"\n(?=[A-Za-z0-9_.\-]+==)", text.split("\n#\n", 1)[1])
    entries = [b for b in blocks if re.match(r"[A-Za-z0-9_.\-]+==", b)]
    assert len(entries) > 50
    for b in entries:
        assert "--hash=sha256:" in b, b.splitlines()[0]
    assert not re.search(r"^\s*--(index-url|extra-index-url|find-links)", text, re.M)  # no machine's index
    assert set(direct_dependencies()) <= set(pins(lock))


def test_every_lock_resolves_the_direct_dependencies_at_the_same_versions():
    per_lock = {p.name: pins(p) for p in LOCKS}
    for name in direct_dependencies():
        versions = {lock: v[name] for lock, v in per_lock.items()}
        assert len(set(versions.values())) == 1, (name, versions)


def test_the_citation_file_is_valid_cff_and_the_readme_cites_the_same():
    cff = yaml.safe_load((ROOT / "CITATION.cff").read_text())
    assert cff["cff-version"] == "1.2.0"
    for key in ("message", "title", "authors", "type", "version", "license"):  # required by CFF 1.2 or used here
        assert cff[key], key
    assert cff["license"] == "BSD-3-Clause"
    assert all("name" in a or "family-names" in a for a in cff["authors"])
    paper = cff["references"][0]
    assert paper["type"] == "article" and paper["year"] == 2014
    assert [a["family-names"] for a in paper["authors"]] == ["Kulkarni", "Sahasrabudhe"]
    readme = (ROOT / "README.md").read_text()
    cite = readme.split("## How to cite", 1)[1].split("\n## ", 1)[0]
    flat = lambda text: re.sub(r"[\s>*]+", " ", text)  # the README quotes and wraps the entries
    assert flat(cff["title"]) in flat(cite) and f"version {cff['version']}" in cite
    assert flat(paper["title"]) in flat(cite) and flat(paper["journal"]) in flat(cite)
    version = re.search(r'^version = "([^"]+)"', (ROOT / "pyproject.toml").read_text(), re.M).group(1)
    assert version == cff["version"]


def test_the_licence_is_there_and_named_in_the_readme():
    assert (ROOT / "LICENSE").read_text().startswith("BSD 3-Clause License")
    assert "BSD-3-Clause" in (ROOT / "README.md").read_text()
