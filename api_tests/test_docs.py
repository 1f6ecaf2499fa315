"""/docs works offline: every script and stylesheet it references is served by the app."""

from __future__ import annotations

from html.parser import HTMLParser
from urllib.parse import urljoin, urlsplit

import httpx


class _AssetCollector(HTMLParser):
    def __init__(self) -> None:
        super().__init__()
        self.urls: list[str] = []

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        values = dict(attrs)
        if tag == "script" and values.get("src"):
            self.urls.append(str(values["src"]))
        if tag == "link" and values.get("href"):
            self.urls.append(str(values["href"]))


def test_docs_assets_are_local_and_served(client: httpx.Client) -> None:
    page = client.get("/docs")
    assert page.status_code == 200
    assert page.headers["content-type"].startswith("text/html")
    collector = _AssetCollector()
    collector.feed(page.text)
    assert len(collector.urls) >= 3  # bundle js, css, favicon
    base = str(client.base_url)
    for url in collector.urls:
        absolute = urljoin(base + "/docs", url)
        assert urlsplit(absolute).netloc == urlsplit(base).netloc, f"off-host asset: {url}"
        asset = client.get(absolute)
        assert asset.status_code == 200, url
        assert len(asset.content) > 100, url
    assert "cdn." not in page.text
    assert '"validatorUrl": null' in page.text  # no badge fetched from swagger.io


def test_docs_js_and_css_content_types(client: httpx.Client) -> None:
    js = client.get("/static/swagger-ui/swagger-ui-bundle.js")
    assert js.status_code == 200
    assert "javascript" in js.headers["content-type"]
    css = client.get("/static/swagger-ui/swagger-ui.css")
    assert css.status_code == 200
    assert css.headers["content-type"].startswith("text/css")


def test_openapi_json_served_and_referenced(client: httpx.Client) -> None:
    page = client.get("/docs").text
    assert "/openapi.json" in page
    spec = client.get("/openapi.json")
    assert spec.status_code == 200
    assert spec.json()["openapi"].startswith("3.")
