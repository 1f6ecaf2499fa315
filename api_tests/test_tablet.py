"""The page for site tablets at /: its HTML, styles, scripts and string tables, all served by
this service from static/ (relative paths), nothing loaded from elsewhere."""

from __future__ import annotations

import re
from html.parser import HTMLParser
from pathlib import Path

import httpx

from api_tests.conftest import Server

STATIC = Path(__file__).resolve().parents[1] / "app" / "static"
MAX_LINES = 300  # every file of the page


class _References(HTMLParser):
    def __init__(self) -> None:
        super().__init__()
        self.urls: list[str] = []
        self.tags: set[str] = set()
        self.texts: list[str] = []  # text in the markup itself (not from a string table)
        self._in: list[str] = []

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        self.tags.add(tag)
        if tag not in ("meta", "link", "input", "br"):
            self._in.append(tag)
        for name, value in attrs:
            if name in ("src", "href", "action", "poster", "data") and value:
                self.urls.append(value)
            if name in ("placeholder", "title", "aria-label", "alt") and value:
                self.texts.append(value)

    def handle_endtag(self, tag: str) -> None:
        if tag in self._in:
            del self._in[len(self._in) - 1 - self._in[::-1].index(tag)]

    def handle_data(self, data: str) -> None:
        if data.strip() and not {"script", "style"} & set(self._in):
            self.texts.append(data.strip())


def _page_files(client: httpx.Client) -> tuple[str, list[str], dict[str, str]]:
    page = client.get("/").text
    refs = _References()
    refs.feed(page)
    bodies = {}
    for url in refs.urls:
        response = client.get("/" + url)
        assert response.status_code == 200, url
        bodies[url] = response.text
    return page, refs.urls, bodies


def test_page_loads_and_references_only_local_assets(client: httpx.Client) -> None:
    response = client.get("/")
    assert response.status_code == 200
    assert response.headers["content-type"].startswith("text/html")
    page, urls, bodies = _page_files(client)
    refs = _References()
    refs.feed(page)
    assert {"script", "button", "select", "input", "link"} <= refs.tags
    # relative to the page (works behind a path prefix) and served by this app from static/
    assert urls and all(re.fullmatch(r"static/[a-z-]+\.(js|css)", u) for u in urls), urls
    assert {"static/tablet.css", "static/tablet.js", "static/strings-en.js",
            "static/strings-de.js"} <= set(urls)  # fmt: skip
    for text in [page, *bodies.values()]:
        assert not re.search(r"https?://|//[a-z0-9.-]+\.[a-z]{2,}/", text, re.IGNORECASE)
        assert "@import" not in text and "url(" not in text
        assert "import(" not in text and "XMLHttpRequest" not in text
    assert 'name="viewport"' in page  # narrow screens
    for url in urls:
        assert len((STATIC / url.removeprefix("static/")).read_text().splitlines()) <= MAX_LINES


def test_no_visible_string_is_written_into_the_markup(client: httpx.Client) -> None:
    refs = _References()
    refs.feed(client.get("/").text)
    # the title is replaced at start; language names are written in their own language
    assert refs.texts == ["Crane: permitted load", "English", "Deutsch"], refs.texts


def test_page_calls_existing_endpoints(client: httpx.Client) -> None:
    _, _, bodies = _page_files(client)
    scripts = "\n".join(bodies.values())
    paths = set(client.get("/openapi.json").json()["paths"])
    called = set(re.findall(r'api\("([a-z-]+)"', scripts))
    assert {"max-load", "ground-classes", "load-chart", "cranes", "capacity-around"} <= called
    assert all(f"/v1/{name}" in paths for name in called)
    assert '"jobs/" +' in scripts and "/v1/jobs/{job_id}" in paths  # poll and cancel
    assert '"cranes/" +' in scripts and "/v1/cranes/{crane_id}" in paths


def test_both_string_tables_have_the_same_keys_and_placeholders() -> None:
    tables = {}
    for lang in ("en", "de"):
        text = (STATIC / f"strings-{lang}.js").read_text()
        pairs = re.findall(r'(?:^|[{,])\s*(?:"([^"]+)"|(\w+)): "((?:[^"\\]|\\.)*)"', text, re.M)
        tables[lang] = {q or k: v for q, k, v in pairs if not (q or k).startswith("gc_")}
    assert len(tables["en"]) > 200
    assert set(tables["en"]) == set(tables["de"])
    for key, english in tables["en"].items():
        german = tables["de"][key]
        fields = sorted(re.findall(r"\{\w+\}", english)), sorted(re.findall(r"\{\w+\}", german))
        assert fields[0] == fields[1], key
    used = set()
    for f in STATIC.glob("tablet*"):
        used |= set(re.findall(r'T\("(\w+)"[,)]', f.read_text()))  # whole keys, not prefixes
        used |= set(re.findall(r'data-t(?:-ph)?="(\w+)"', f.read_text()))
    assert used - set(tables["en"]) == set(), "keys used by the page but in no table"


def test_page_is_open_when_api_keys_are_on(auth_server: Server) -> None:
    with auth_server.client() as client:
        assert client.get("/").status_code == 200
        assert client.get("/static/tablet.js").status_code == 200
        assert client.get("/v1/ground-classes").status_code == 401
