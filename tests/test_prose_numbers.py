"""No hand-typed results in a notebook's prose (issue 17): every number that its markdown states
with a unit (µm, Hz, %, N, rpm, ...) or with a decimal point must be one the notebook's code or
outputs contain (a parameter, a constant it uses, a printed result), an input of data/*.csv or of the packaged tables (the
rigs, bearings, records), or one of the paper's own numbers quoted in the claims table. References
(Eq., Fig., Section, Table, notebook, page and volume numbers), equations ($...$) and the
References section are not results. A number typed into prose that the code does not print can drift from the code's."""

import json
import re
from pathlib import Path

import pandas as pd
import pytest

ROOT = Path(__file__).resolve().parents[1]
EXECUTED = ROOT / "results" / "notebooks"
UNITS = r"%|µm|um|Hz|kHz|N\b|rpm|mm|ms|s\b|°|deg|m/s²|dB|rad/s|x\b|×"
# a number starts after a space, a bracket, a sign, a range's dash or a factor's x; "e" notation too
START = r"(?:(?<=[x×])|(?<![\w.^/]))"
WITH_UNIT = re.compile(rf"{START}(\d+(?:\.\d+)?(?:e[-+]?\d+)?)\s?(?:{UNITS})")
DECIMAL = re.compile(rf"{START}(\d+\.\d+(?:e[-+]?\d+)?|\d+e[-+]?\d+)(?![\w.])")
# what a number right after these words refers to is not a result
REFERENCE = re.compile(
    r"(Eqs?\.|Figs?\.|Sections?|Table|§|notebooks?|Conclusions?|pp?\.|vol\.|issue|[(,]\s*\d{4}[),])\s*[\d.,\s\-–]*$"
)


def inputs() -> str:
    """The text in which an input number may appear: the CSV inputs and the paper's quoted words."""
    tables = sorted((ROOT / "data").glob("*.csv")) + sorted((ROOT / "src" / "bearingmodel" / "tables").glob("*.csv"))
    text = "\n".join(p.read_text() for p in tables)
    claims = ROOT / "results" / "tables" / "paper_claims.csv"
    if claims.exists():
        text += "\n" + "\n".join(pd.read_csv(claims).paper_says)
    return text


def typed_numbers(nb: Path, allowed_extra: str = ""):
    """The numbers of ``nb``'s markdown that neither its code, its outputs nor the inputs contain."""
    d = json.loads(nb.read_text())
    code, out, md = [], [], []
    for c in d["cells"]:
        src = "".join(c["source"])
        (md if c["cell_type"] == "markdown" else code).append(src)
        for o in c.get("outputs", []):
            out.append("".join(o.get("text", "")))
            out.append("".join(o.get("data", {}).get("text/plain", "")))
    hay = "\n".join(code + out) + "\n" + allowed_extra
    found = lambda v: re.search(r"(?<![\d.])" + re.escape(v) + r"(?!\d)", hay)  # noqa: E731
    bad = []
    for text in md:
        text = text.split("## References")[0]
        text = re.sub(r"\$[^$]*\$", lambda m: " " * len(m.group(0)), text)  # an equation's numbers are the equation's
        for pattern in (WITH_UNIT, DECIMAL):
            for m in pattern.finditer(text):
                v = m.group(1)
                before = text[max(0, m.start() - 40) : m.start()]
                if found(v) or REFERENCE.search(before) or (v, m.start()) in [(b[0], b[2]) for b in bad]:
                    continue
                bad.append((v, text[max(0, m.start() - 35) : m.end() + 10].replace("\n", " "), m.start()))
    return [(v, ctx) for v, ctx, _ in bad]


def test_no_notebook_types_a_number_its_code_does_not_give():
    notebooks = sorted(EXECUTED.glob("*.ipynb"))
    if not notebooks:
        pytest.fail("no executed notebooks: the results are committed; run make figures")
    extra = inputs()
    bad = {nb.stem: typed_numbers(nb, extra) for nb in notebooks}
    bad = {k: v for k, v in bad.items() if v}
    assert not bad, "numbers typed into prose that the notebook does not compute or print: " + "; ".join(
        f"{k}: " + ", ".join(f"{v!r} in '…{ctx}…'" for v, ctx in items) for k, items in bad.items()
    )


def test_the_check_finds_a_typed_number_and_passes_a_printed_one(tmp_path):
    nb = {
        "cells": [
            {"cell_type": "markdown", "source": ["The line is 2.71 µm high (Eq. 9.4, Fig. 14), 3.33 Hz apart."]},
            {"cell_type": "code", "source": ["print(x)"], "outputs": [{"text": ["line 2.71 um\n"]}]},
        ]
    }
    p = tmp_path / "probe.ipynb"
    p.write_text(json.dumps(nb))
    assert [v for v, _ in typed_numbers(p)] == ["3.33"]
