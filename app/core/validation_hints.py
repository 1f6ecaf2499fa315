"""Describe what a request field accepts, from the app's OpenAPI (JSON Schema) document.

Used by the 422 handler to fill ``allowed`` (e.g. ``"0.5 <= value <= 30"``) from the schema's
own constraints rather than from hand-written strings.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from starlette.routing import compile_path

Schema = Mapping[str, Any]


def _fmt(value: Any) -> str:
    if isinstance(value, float) and value.is_integer() and abs(value) < 1e15:
        return str(int(value))
    return str(value)


class SchemaIndex:
    """Looks up the schema node for a validation-error location of one operation."""

    def __init__(self, openapi: Schema) -> None:
        self._openapi = openapi
        self._components: Schema = openapi.get("components", {}).get("schemas", {})

    def resolve(self, node: Schema) -> Schema:
        seen = 0
        while "$ref" in node and seen < 32:
            node = self._components.get(str(node["$ref"]).rsplit("/", 1)[-1], {})
            seen += 1
        return node

    def operation(self, path: str, method: str) -> Schema | None:
        """The OpenAPI operation serving a concrete request path such as '/v1/jobs/abc'."""
        paths: Schema = self._openapi.get("paths", {})
        candidates = [path] if path in paths else []
        candidates += [t for t in paths if t != path and compile_path(t)[0].match(path)]
        for template in candidates:
            operation = paths[template].get(method.lower())
            if isinstance(operation, Mapping):
                return operation
        return None

    def root(self, path: str, method: str, location: str, name: str | None) -> Schema | None:
        operation = self.operation(path, method)
        if operation is None:
            return None
        if location == "body":
            content = operation.get("requestBody", {}).get("content", {})
            for media in content.values():
                if isinstance(media, Mapping) and "schema" in media:
                    return self.resolve(media["schema"])
            return None
        for param in operation.get("parameters", []):
            if param.get("in") == location and param.get("name") == name:
                return self.resolve(param.get("schema", {}))
        return None

    def walk(self, node: Schema, parts: Sequence[str | int]) -> Schema | None:
        """Follow ``parts`` (property names, list indices, union tags) down from ``node``."""
        for part in parts:
            node = self.resolve(node)
            child = self._child(node, part)
            if child is None:
                if _branches(node):
                    continue  # a union-member label such as 'float' or a tag value
                return None
            node = child
        return self.resolve(node)

    def field_parts(self, node: Schema, parts: Sequence[str | int]) -> list[str | int]:
        """``parts`` without union-member labels and discriminator tags.

        Pydantic puts the member label (``'float'``, a ``Tag``) or the tag value (``'slewing'``)
        of a union into an error's location; the client's field path has neither. A part is
        kept when it is a list index, a property (of the node or one of its union members) or
        a mapping key, and a last part outside a union is kept too (an unknown field's name).
        """
        kept: list[str | int] = []
        current: Schema | None = node
        for position, part in enumerate(parts):
            if current is None:
                kept.append(part)
                continue
            current = self.resolve(current)
            last = position == len(parts) - 1
            if (
                isinstance(part, int)
                or self._has_property(current, part)
                or (last and not _branches(current))
            ):
                kept.append(part)
            child = self._child(current, part)
            current = child if child is not None else (current if _branches(current) else None)
        return kept

    def _has_property(self, node: Schema, name: str, depth: int = 0) -> bool:
        node = self.resolve(node)
        if name in node.get("properties", {}) or isinstance(
            node.get("additionalProperties"), Mapping
        ):
            return True
        return depth < 4 and any(self._has_property(b, name, depth + 1) for b in _branches(node))

    def _child(self, node: Schema, part: str | int) -> Schema | None:
        props = node.get("properties", {})
        if isinstance(part, str) and part in props:
            return dict(props[part])
        if isinstance(part, int):
            prefix = node.get("prefixItems")
            if isinstance(prefix, list) and part < len(prefix):
                return dict(prefix[part])
            if isinstance(node.get("items"), Mapping):
                return dict(node["items"])
        if isinstance(node.get("additionalProperties"), Mapping):
            return dict(node["additionalProperties"])
        mapping = node.get("discriminator", {}).get("mapping", {})
        if isinstance(part, str) and part in mapping:
            return self.resolve({"$ref": mapping[part]})
        for branch in _branches(node):
            found = self._child(self.resolve(branch), part)
            if found is not None:
                return found
        return None

    def describe(self, node: Schema, depth: int = 0) -> str | None:
        """A short human description of the accepted values, or None if unconstrained."""
        node = self.resolve(node)
        tag = node.get("discriminator", {})
        if isinstance(tag.get("mapping"), Mapping) and tag.get("propertyName"):
            return f"an object with {tag['propertyName']} one of: " + ", ".join(tag["mapping"])
        branches = _branches(node)
        if branches and depth < 3:
            texts = [self.describe(b, depth + 1) or _type_name(self.resolve(b)) for b in branches]
            return " or ".join(t for t in texts if t) or None
        if "const" in node:
            return f"exactly {node['const']!r}"
        if "enum" in node:
            return "one of: " + ", ".join(str(v) for v in node["enum"])
        kind = node.get("type")
        if kind in ("number", "integer"):
            return _numeric(node, kind)
        if kind == "string":
            return _string(node)
        if kind == "array":
            return _array(node, self.describe(node.get("items", {}), depth + 1))
        if kind == "object" and node.get("additionalProperties") is False:
            return "an object with fields: " + ", ".join(node.get("properties", {}))
        return _type_name(node)

    def discriminator_tags(self, node: Schema, depth: int = 0) -> list[str]:
        """The tag values of the first discriminated union at or below ``node``."""
        node = self.resolve(node)
        mapping = node.get("discriminator", {}).get("mapping")
        if isinstance(mapping, Mapping):
            return [str(tag) for tag in mapping]
        for branch in _branches(node) if depth < 3 else []:
            tags = self.discriminator_tags(branch, depth + 1)
            if tags:
                return tags
        return []

    def known_fields(self, node: Schema) -> list[str]:
        return list(self.resolve(node).get("properties", {}))


def _branches(node: Schema) -> list[Schema]:
    for key in ("anyOf", "oneOf"):
        if isinstance(node.get(key), list):
            return list(node[key])
    return []


def _type_name(node: Schema) -> str | None:
    names = {
        "number": "a finite number",
        "integer": "an integer",
        "string": "a string",
        "boolean": "true or false",
        "array": "a list",
        "object": "an object",
        "null": "null",
    }
    kind = node.get("type")
    return names.get(kind) if isinstance(kind, str) else None


def _numeric(node: Schema, kind: str) -> str:
    low = _fmt(node["minimum"]) + " <= " if "minimum" in node else ""
    low = _fmt(node["exclusiveMinimum"]) + " < " if "exclusiveMinimum" in node else low
    high = " <= " + _fmt(node["maximum"]) if "maximum" in node else ""
    high = " < " + _fmt(node["exclusiveMaximum"]) if "exclusiveMaximum" in node else high
    noun = "an integer" if kind == "integer" else "a finite number"
    if not low and not high:
        return noun
    return f"{noun}, {low}value{high}"


def _string(node: Schema) -> str:
    parts = ["a string"]
    low, high = node.get("minLength"), node.get("maxLength")
    if low is not None or high is not None:
        parts.append(f"of length {low or 0}..{high if high is not None else 'any'}")
    if "pattern" in node:
        parts.append(f"matching {node['pattern']}")
    return " ".join(parts)


def _array(node: Schema, items: str | None) -> str:
    low, high = node.get("minItems"), node.get("maxItems")
    if low is not None and low == high:
        size = f"a list of exactly {low} items"
    elif low is not None or high is not None:
        size = f"a list of {low or 0}..{high if high is not None else 'any'} items"
    else:
        size = "a list"
    return f"{size}, each {items}" if items else size
