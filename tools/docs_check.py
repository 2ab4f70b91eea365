"""Check the documentation site (``make docs``, ``make docs-check``): no missing image, no broken link.

    python tools/docs_check.py SITE                          static check of every page (no browser)
    python tools/docs_check.py --browser SITE [PAGE ...] [--screenshots DIR]

SITE is Sphinx's HTML output (build/docs/html). The static check parses every page (``**/*.html`` but the theme's _static/):
each <img> is a file of the site that is an image, or a data: URI that decodes to one; each other
source a page loads (script, style sheet, icon) is a file of the site, not something from the
network; each local <a href> names a file of the site and, after #, an id on that page; no page
names an absolute path of the machine (``--forbid PATH``, repeatable). Links out (http, https,
mailto) are not followed.

The browser check loads PAGEs (default: index.html and notebooks/04_time_response.html) in headless
Chromium (``CHROMIUM``, else chromium or chromium-browser on PATH) and asks the page itself: every
image decoded (naturalWidth > 0), every local link's file readable and its #id present, every MathML
formula drawn with a width. With --screenshots it saves what a reader sees, one PNG a page.
"""

import base64
import binascii
import html
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
from html.parser import HTMLParser
from pathlib import Path, PurePosixPath
from urllib.parse import unquote, urlsplit

SIGNATURES = {
    "image/png": b"\x89PNG\r\n\x1a\n",
    "image/jpeg": b"\xff\xd8\xff",
    "image/gif": b"GIF8",
}
FILE_SIGNATURES = {".png": SIGNATURES["image/png"], ".jpg": b"\xff\xd8\xff", ".jpeg": b"\xff\xd8\xff", ".gif": b"GIF8"}
LOADED = {"img": "src", "script": "src", "iframe": "src", "source": "src", "link": "href"}
# <link rel=...> that a browser loads (the others, e.g. rel="index" or "next", are links to follow)
LOADED_RELS = {"stylesheet", "preload", "icon", "shortcut", "modulepreload", "prefetch", "manifest"}
DEFAULT_PAGES = ["index.html", "notebooks/04_time_response.html"]


class Page(HTMLParser):
    """The ids, links and loaded sources of one HTML page."""

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.ids: set[str] = set()
        self.links: list[str] = []  # <a href>, <link rel="next"> and the like
        self.loads: list[tuple[str, str]] = []  # (tag, url) of what the page loads

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        for key in ("id", "name") if tag == "a" else ("id",):
            if a.get(key):
                self.ids.add(a[key])
        if tag == "a" and a.get("href") is not None:
            self.links.append(a["href"])
        elif tag == "link" and a.get("href") is not None:
            rels = set((a.get("rel") or "").lower().split())
            (self.loads.append((tag, a["href"])) if rels & LOADED_RELS else self.links.append(a["href"]))
        elif tag in LOADED and a.get(LOADED[tag]) is not None:
            self.loads.append((tag, a[LOADED[tag]]))


def parse(path: Path) -> Page:
    page = Page()
    page.feed(path.read_text(encoding="utf-8"))
    return page


def data_uri_problem(url: str) -> str | None:
    head, _, payload = url[5:].partition(",")
    mime = head.split(";")[0]
    if not head.endswith(";base64"):
        return None if mime == "image/svg+xml" and payload else f"an empty or unencoded image ({mime})"
    try:
        raw = base64.b64decode(payload, validate=True)
    except binascii.Error:
        return f"an image ({mime}) whose base64 does not decode"
    if not raw or (mime in SIGNATURES and not raw.startswith(SIGNATURES[mime])):
        return f"an image ({mime}) whose {len(raw)} bytes are not one"
    return None


def image_file_problem(path: Path) -> str | None:
    sig = FILE_SIGNATURES.get(path.suffix.lower())
    if path.stat().st_size == 0:
        return "is empty"
    if sig and not path.read_bytes()[: len(sig)] == sig:
        return f"is not a {path.suffix} image"
    if path.suffix.lower() == ".svg" and b"<svg" not in path.read_bytes()[:4096]:
        return "is not an SVG image"
    return None


def _resolve(site: Path, page: str, path: str) -> str | None:
    """The site-relative POSIX path a relative URL path names from ``page``, None if it leaves the site."""
    parts = []
    for part in (PurePosixPath(page).parent / path).parts:
        if part == "..":
            if not parts:
                return None
            parts.pop()
        elif part != ".":
            parts.append(part)
    return "/".join(parts)


def is_asset(site: Path, path: Path) -> bool:
    """A file of the theme's assets (_static/: e.g. its Jinja macros as .html), not a page."""
    return path.relative_to(site).parts[0] == "_static"


def static_problems(site: Path, forbidden=()) -> list[str]:
    """Every problem of the site in folder ``site``, one line each (empty: none). ``forbidden``:
    strings no page may contain (the absolute folders the site was built from and in)."""
    site = site.resolve()
    if not (site / "index.html").is_file():
        return [f"{site.name}/index.html is missing"]
    files = sorted(p.relative_to(site).as_posix() for p in site.rglob("*.html") if not is_asset(site, p))
    pages = {name: parse(site / name) for name in files}
    problems = []
    for name, page in pages.items():
        text = (site / name).read_text(encoding="utf-8")
        problems += [f"{name}: names the absolute path {s}" for s in forbidden if s and s in text]
        for tag, url in page.loads:
            parts = urlsplit(url)
            if parts.scheme == "data":
                why = data_uri_problem(url)
                if why:
                    problems.append(f"{name}: <{tag}> holds {why}")
                continue
            if parts.scheme or parts.netloc:
                problems.append(f"{name}: <{tag}> loads {url[:80]} from outside the site (it is offline)")
                continue
            if url.startswith("/") or not parts.path:
                problems.append(f"{name}: <{tag}> source {url!r} is empty or an absolute path")
                continue
            target = _resolve(site, name, unquote(parts.path))
            if target is None or not (site / target).is_file():
                problems.append(f"{name}: <{tag}> source {url} does not exist")
            elif tag == "img" and (why := image_file_problem(site / target)):
                problems.append(f"{name}: <img> source {url} {why}")
        for url in page.links:
            parts = urlsplit(url)
            if parts.scheme in ("http", "https", "mailto") or url.startswith("javascript:"):
                continue  # a link out of the site: it works where there is a network
            if parts.scheme or parts.netloc or url.startswith("/"):
                problems.append(f"{name}: link {url[:80]} is an absolute path or an unknown scheme")
                continue
            target = _resolve(site, name, unquote(parts.path)) if parts.path else name
            if target is not None and (site / target).is_dir():
                target = f"{target}/index.html".lstrip("/")
            if target is None or not (site / target).is_file():
                problems.append(f"{name}: link {url} names no file of the site")
            elif parts.fragment and target in pages:
                if not {parts.fragment, unquote(parts.fragment)} & pages[target].ids:
                    problems.append(f"{name}: link {url} names no id on {target}")
    return problems


# Runs in the page once it has loaded: what the browser shows, as JSON in <pre id="docs-check">.
PROBE = r"""<script>
window.addEventListener("load", () => {
  const problems = [], pages = {};
  const images = Array.from(document.images);
  images.forEach((img, i) => {
    if (!img.complete || img.naturalWidth === 0) problems.push(`image ${i + 1} not shown: ${img.src.slice(0, 100)}`);
  });
  const links = Array.from(document.querySelectorAll("a[href]"));
  for (const a of links) {
    const url = new URL(a.getAttribute("href"), document.baseURI);
    if (url.protocol !== "file:") continue;
    const file = url.href.split("#")[0];
    if (!(file in pages)) {
      try {
        const req = new XMLHttpRequest();
        req.open("GET", file, false);
        req.send();
        pages[file] = file.endsWith(".html") ? new DOMParser().parseFromString(req.responseText, "text/html") : true;
      } catch (e) { pages[file] = null; }
    }
    // as a browser scrolls to it: the id as written in the link, else percent-decoded
    const ids = [url.hash.slice(1), decodeURIComponent(url.hash.slice(1))];
    const found = (doc) => doc === true || ids.some((id) => doc.getElementById(id) || doc.getElementsByName(id).length);
    if (pages[file] === null) problems.push(`broken link: ${a.getAttribute("href")} (no such file)`);
    else if (url.hash.length > 1 && !found(pages[file])) problems.push(`broken link: ${a.getAttribute("href")} (no such id)`);
  }
  const maths = Array.from(document.querySelectorAll("math"));
  maths.forEach((m, i) => {
    if (m.getBoundingClientRect().width === 0 && m.checkVisibility()) problems.push(`formula ${i + 1} not drawn: ${m.textContent.slice(0, 40)}`);
  });
  const out = document.createElement("pre");
  out.id = "docs-check";
  out.textContent = JSON.stringify({images: images.length, links: links.length, math: maths.length, problems});
  document.body.appendChild(out);
});
</script>"""


def find_chromium() -> str | None:
    return os.environ.get("CHROMIUM") or shutil.which("chromium") or shutil.which("chromium-browser")


def chromium_args(chromium: str, profile: str) -> list[str]:
    args = [chromium, "--headless", "--disable-gpu", "--no-first-run", f"--user-data-dir={profile}"]
    if hasattr(os, "geteuid") and os.geteuid() == 0:
        args.append("--no-sandbox")  # Chromium refuses to run as root with its sandbox
    return args


def browser_report(site: Path, page: str, chromium: str, screenshot: Path | None = None) -> dict:
    """Load ``page`` of ``site`` in headless Chromium; what it showed: counts and problems.

    The page is loaded from a copy beside it (same folder: its relative sources and links resolve as
    in the original) with the probe script added."""
    target = (site / page).resolve()
    empty = {"images": 0, "links": 0, "math": 0}
    if not target.is_file():
        return {**empty, "problems": [f"{page} is not a page of {site}"]}
    text = target.read_text(encoding="utf-8")
    if "</body>" not in text:
        return {**empty, "problems": [f"{page} has no </body>"]}
    probed = text.replace("</body>", PROBE + "</body>", 1)
    copy = target.with_name(f".docs-check-{target.name}")
    try:
        copy.write_text(probed, encoding="utf-8")
        with tempfile.TemporaryDirectory() as tmp:
            args = chromium_args(chromium, str(Path(tmp) / "profile"))
            run = subprocess.run(
                args + ["--allow-file-access-from-files", "--virtual-time-budget=10000", "--dump-dom", copy.as_uri()],
                capture_output=True,
                text=True,
                timeout=180,
            )
            if screenshot is not None:
                subprocess.run(
                    args
                    + ["--window-size=1280,4000", "--hide-scrollbars", "--virtual-time-budget=5000"]
                    + [f"--screenshot={screenshot.resolve()}", target.as_uri()],
                    capture_output=True,
                    timeout=180,
                )
    finally:
        copy.unlink(missing_ok=True)
    # (the theme's script gives every <pre> a tabindex)
    found = re.search(r'<pre id="docs-check"[^>]*>(.*?)</pre>', run.stdout, re.S)
    if run.returncode != 0 or not found:
        tail = (run.stderr or "").strip().splitlines()[-3:]
        return {**empty, "problems": [f"{page}: Chromium gave no report: {tail}"]}
    report = json.loads(html.unescape(found.group(1)))
    expected = sum(tag == "img" for tag, _ in parse(target).loads)
    if report["images"] != expected:
        report["problems"].append(f"the browser found {report['images']} images, the page has {expected}")
    return report


def main(argv) -> int:
    browser = "--browser" in argv
    argv = [a for a in argv if a != "--browser"]
    shots, forbidden = None, []
    while "--screenshots" in argv or "--forbid" in argv:
        opt = "--screenshots" if "--screenshots" in argv else "--forbid"
        i = argv.index(opt)
        if i + 1 >= len(argv):
            print(__doc__)
            return 2
        if opt == "--screenshots":
            shots = Path(argv[i + 1])
        else:
            forbidden.append(argv[i + 1])
        del argv[i : i + 2]
    if not argv:
        print(__doc__)
        return 2
    site, pages = Path(argv[0]), argv[1:] or DEFAULT_PAGES
    if not (site / "index.html").exists():
        print(f"docs_check: no site in {site}: run make docs first")
        return 1
    if not browser:
        problems = static_problems(site, forbidden)
        n = sum(not is_asset(site, p) for p in site.rglob("*.html"))
        print("\n".join(problems) or f"docs_check: {n} pages, every image and local link resolves")
        return 1 if problems else 0
    chromium = find_chromium()
    if not chromium:
        print("docs_check: no Chromium (set CHROMIUM=, or install it: apt-get install chromium)")
        return 1
    if shots:
        shots.mkdir(parents=True, exist_ok=True)
    failed = False
    for page in pages:
        shot = shots / f"{Path(page).stem}.png" if shots else None
        r = browser_report(site, page, chromium, shot)
        failed |= bool(r["problems"])
        seen = f"{r['images']} images, {r['links']} links, {r['math']} formulas checked"
        print(f"{'FAIL' if r['problems'] else 'ok  '}  {page}: {seen}" + (f", screenshot {shot}" if shot else ""))
        for p in r["problems"]:
            print(f"      {p}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
