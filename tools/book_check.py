"""Check the book (``make book``, ``make book-check``): no missing image, no broken link, nothing remote.

    python tools/book_check.py BOOK                         static check of every page (no browser)
    python tools/book_check.py --browser BOOK [PAGE ...] [--screenshots DIR]

The static check parses every page: each <img> is a data: URI that decodes to an image or a file of
the book; each relative href names a page of the book and, after #, an id on it; nothing is loaded
from the network (a script, a style sheet, an image) and no link or source is an absolute path.
The browser check loads PAGEs (default: index.html and 04_time_response.html) in headless Chromium
(``CHROMIUM``, else chromium or chromium-browser on PATH) and asks the page itself: every image
decoded (naturalWidth > 0), every relative link's file readable and its #id present, every MathML
formula drawn with a width. With --screenshots it also saves what a reader sees, one PNG a page.
"""

import base64
import binascii
import html
import json
import os
import shutil
import subprocess
import sys
import tempfile
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urlsplit

SIGNATURES = {"image/png": b"\x89PNG\r\n\x1a\n", "image/jpeg": b"\xff\xd8\xff", "image/gif": b"GIF8"}
LOADED = {"img": "src", "script": "src", "iframe": "src", "source": "src", "link": "href"}


class Page(HTMLParser):
    """The ids, links and loaded sources of one HTML page."""

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.ids: set[str] = set()
        self.links: list[str] = []  # <a href>
        self.loads: list[tuple[str, str]] = []  # (tag, url) of what the page loads

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        for key in ("id", "name") if tag == "a" else ("id",):
            if a.get(key):
                self.ids.add(a[key])
        if tag == "a" and a.get("href") is not None:
            self.links.append(a["href"])
        if tag in LOADED and a.get(LOADED[tag]) is not None:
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


def static_problems(book: Path, forbidden=()) -> list[str]:
    """Every problem of the book in folder ``book``, one line each (empty: none). ``forbidden``:
    strings no page may contain (the absolute folders the book was built from and in)."""
    book = book.resolve()
    files = sorted(book.glob("*.html"))
    if not (book / "index.html").exists():
        return [f"{book.name}/index.html is missing"]
    pages = {f.name: parse(f) for f in files}
    problems = []
    for name, page in pages.items():
        text = (book / name).read_text(encoding="utf-8")
        problems += [f"{name}: names the absolute path {s}" for s in forbidden if s and s in text]
        for tag, url in page.loads:
            parts = urlsplit(url)
            if parts.scheme == "data":
                why = data_uri_problem(url)
                if why:
                    problems.append(f"{name}: <{tag}> holds {why}")
            elif parts.scheme or parts.netloc:
                problems.append(f"{name}: <{tag}> loads {url[:80]} from outside the book (the book is offline)")
            elif url.startswith("/") or not url:
                problems.append(f"{name}: <{tag}> source {url!r} is empty or an absolute path")
            elif not (book / unquote(parts.path)).is_file():
                problems.append(f"{name}: <{tag}> source {url} does not exist")
        for url in page.links:
            parts = urlsplit(url)
            if parts.scheme in ("http", "https", "mailto"):
                continue  # a link out of the book: it works where there is a network
            if parts.scheme or parts.netloc or url.startswith("/"):
                problems.append(f"{name}: link {url[:80]} is an absolute path or an unknown scheme")
                continue
            target = unquote(parts.path) or name
            if target not in pages:
                problems.append(f"{name}: link {url} names no page of the book")
            elif parts.fragment and not {parts.fragment, unquote(parts.fragment)} & pages[target].ids:
                problems.append(f"{name}: link {url} names no id on {target}")
    return problems


# Runs in the page once it has loaded: what the browser shows, as JSON in <pre id="book-check">.
PROBE = r"""<script>
window.addEventListener("load", () => {
  const problems = [], pages = {};
  const images = Array.from(document.images);
  images.forEach((img, i) => {
    if (!img.complete || img.naturalWidth === 0) problems.push(`image ${i + 1} not shown: ${img.src.slice(0, 80)}`);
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
        pages[file] = new DOMParser().parseFromString(req.responseText, "text/html");
      } catch (e) { pages[file] = null; }
    }
    // as a browser scrolls to it: the id as written in the link, else percent-decoded
    const ids = [url.hash.slice(1), decodeURIComponent(url.hash.slice(1))];
    const found = (doc) => ids.some((id) => doc.getElementById(id) || doc.getElementsByName(id).length);
    if (pages[file] === null) problems.push(`broken link: ${a.getAttribute("href")} (no such file)`);
    else if (url.hash && !found(pages[file])) problems.push(`broken link: ${a.getAttribute("href")} (no such id)`);
  }
  const maths = Array.from(document.querySelectorAll("math"));
  maths.forEach((m, i) => {
    if (m.getBoundingClientRect().width === 0) problems.push(`formula ${i + 1} not drawn: ${m.textContent.slice(0, 40)}`);
  });
  const out = document.createElement("pre");
  out.id = "book-check";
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


def browser_report(book: Path, page: str, chromium: str, screenshot: Path | None = None) -> dict:
    """Load ``page`` of ``book`` in headless Chromium; what it showed: counts and problems."""
    target = (book / page).resolve()
    if not target.is_file():
        return {"images": 0, "links": 0, "math": 0, "problems": [f"{page} is not a page of {book}"]}
    text = target.read_text(encoding="utf-8")
    if "<head>" not in text or "</body>" not in text:
        return {"images": 0, "links": 0, "math": 0, "problems": [f"{page} has no <head> or no </body>"]}
    base = f'<head><base href="{html.escape(target.as_uri())}">'
    probed = text.replace("<head>", base, 1).replace("</body>", PROBE + "</body>", 1)
    with tempfile.TemporaryDirectory() as tmp:
        copy = Path(tmp) / "page.html"
        copy.write_text(probed, encoding="utf-8")
        args = chromium_args(chromium, str(Path(tmp) / "profile"))
        run = subprocess.run(
            args + ["--allow-file-access-from-files", "--virtual-time-budget=10000", "--dump-dom", copy.as_uri()],
            capture_output=True,
            text=True,
            timeout=180,
        )
        if screenshot is not None:
            subprocess.run(
                args + ["--window-size=1280,1800", "--hide-scrollbars", f"--screenshot={screenshot}", target.as_uri()],
                capture_output=True,
                timeout=180,
            )
    start = run.stdout.find('<pre id="book-check">')
    if run.returncode != 0 or start < 0:
        tail = (run.stderr or "").strip().splitlines()[-3:]
        return {"images": 0, "links": 0, "math": 0, "problems": [f"{page}: Chromium gave no report: {tail}"]}
    end = run.stdout.index("</pre>", start)
    report = json.loads(html.unescape(run.stdout[start + len('<pre id="book-check">') : end]))
    expected = sum(tag == "img" for tag, _ in parse(target).loads)
    if report["images"] != expected:
        report["problems"].append(f"the browser found {report['images']} images, the page has {expected}")
    return report


def main(argv) -> int:
    browser = "--browser" in argv
    argv = [a for a in argv if a != "--browser"]
    shots = None
    if "--screenshots" in argv:
        i = argv.index("--screenshots")
        shots = Path(argv[i + 1])
        del argv[i : i + 2]
    if not argv:
        print(__doc__)
        return 2
    book, pages = Path(argv[0]), argv[1:] or ["index.html", "04_time_response.html"]
    if not (book / "index.html").exists():
        print(f"book_check: no book in {book}: run make book first")
        return 1
    if not browser:
        problems = static_problems(book)
        print("\n".join(problems) or f"book_check: {len(list(book.glob('*.html')))} pages, no problem")
        return 1 if problems else 0
    chromium = find_chromium()
    if not chromium:
        print("book_check: no Chromium (set CHROMIUM=, or install it: apt-get install chromium)")
        return 1
    if shots:
        shots.mkdir(parents=True, exist_ok=True)
    failed = False
    for page in pages:
        shot = shots / f"{Path(page).stem}.png" if shots else None
        r = browser_report(book, page, chromium, shot)
        failed |= bool(r["problems"])
        seen = f"{r['images']} images, {r['links']} links, {r['math']} formulas checked"
        print(f"{'FAIL' if r['problems'] else 'ok  '}  {page}: {seen}" + (f", screenshot {shot}" if shot else ""))
        for p in r["problems"]:
            print(f"      {p}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
