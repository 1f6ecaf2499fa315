"""The page for site tablets at /: one self-contained file, nothing loaded from elsewhere."""

from __future__ import annotations

import re
from html.parser import HTMLParser

import httpx

from api_tests.conftest import Server


class _References(HTMLParser):
    def __init__(self) -> None:
        super().__init__()
        self.urls: list[str] = []
        self.tags: set[str] = set()

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        self.tags.add(tag)
        for name, value in attrs:
            if name in ("src", "href", "action", "poster", "data") and value:
                self.urls.append(value)


def test_page_loads_and_references_only_local_assets(client: httpx.Client) -> None:
    response = client.get("/")
    assert response.status_code == 200
    assert response.headers["content-type"].startswith("text/html")
    page = response.text
    refs = _References()
    refs.feed(page)
    assert {"script", "style", "button", "select", "input"} <= refs.tags
    assert refs.urls == []  # scripts and styles are inline; no links, images, fonts
    assert not re.search(r"https?://|//[a-z0-9.-]+\.[a-z]{2,}/", page, re.IGNORECASE)
    assert "@import" not in page and "url(" not in page
    assert 'name="viewport"' in page  # narrow screens
    assert len(page.splitlines()) <= 600


def test_page_calls_existing_endpoints(client: httpx.Client) -> None:
    page = client.get("/").text
    paths = set(client.get("/openapi.json").json()["paths"])
    called = set(re.findall(r'api\("([a-z-]+)"', page))
    assert {"max-load", "ground-classes"} <= called
    assert all(f"/v1/{name}" in paths for name in called)


def test_page_is_open_when_api_keys_are_on(auth_server: Server) -> None:
    with auth_server.client() as client:
        assert client.get("/").status_code == 200
        assert client.get("/v1/ground-classes").status_code == 401
