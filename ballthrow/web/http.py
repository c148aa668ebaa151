"""Request bodies and errors for the JSON API: every bad request is a 4xx JSON object
``{"error": "one line", "field": "name or null"}`` raised before any state changes."""

from __future__ import annotations

import json
import math
from collections.abc import Iterable
from typing import Any

from starlette.requests import Request
from starlette.responses import JSONResponse

MAX_BODY = 16 * 1024  # bytes
MAX_DEPTH = 32  # levels of nested arrays and objects in a body (the API's deepest is 3)


class ApiError(Exception):
    def __init__(self, status: int, message: str, field: str | None = None):
        super().__init__(message)
        self.status, self.message, self.field = status, message, field

    def response(self) -> JSONResponse:
        return JSONResponse({"error": self.message, "field": self.field}, status_code=self.status)


def _nesting(text: str) -> int:
    """How deep arrays and objects nest in JSON text (brackets in strings skipped), counted no
    further than one level past MAX_DEPTH: the parser recurses once a level, and Python's stack
    is finite. One pass, whatever the text."""
    depth = deepest = 0
    in_string = escaped = False
    for ch in text:
        if in_string:
            if escaped:
                escaped = False
            elif ch == "\\":
                escaped = True
            elif ch == '"':
                in_string = False
        elif ch == '"':
            in_string = True
        elif ch in "[{":
            depth += 1
            if depth > deepest:
                deepest = depth
                if deepest > MAX_DEPTH:
                    break
        elif ch in "]}":
            depth -= 1
    return deepest


async def read_json(request: Request, max_bytes: int = MAX_BODY) -> dict[str, Any]:
    """The request's JSON object, read no further than ``max_bytes`` (413 past it); malformed
    JSON, arrays and objects nested more than ``MAX_DEPTH`` levels deep, or anything but an
    object is a 400. NaN and Infinity literals (not JSON, but sent by some clients) parse as
    floats, so the field's check rejects them by name."""
    declared = request.headers.get("content-length")
    if declared is not None and declared.isdigit() and int(declared) > max_bytes:
        raise ApiError(413, f"request body is {declared} bytes; the limit is {max_bytes}", "body")
    chunks, size = [], 0
    async for chunk in request.stream():
        size += len(chunk)
        if size > max_bytes:
            raise ApiError(413, f"request body is over the limit of {max_bytes} bytes", "body")
        chunks.append(chunk)
    raw = b"".join(chunks)
    if not raw.strip():
        return {}
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as e:
        raise ApiError(400, f"malformed JSON body ({e})", "body") from None
    if _nesting(text) > MAX_DEPTH:
        raise ApiError(400, f"body: arrays and objects nested more than {MAX_DEPTH} levels deep (the limit)", "body")
    try:
        body = json.loads(text, parse_constant=float)
    except ValueError as e:
        raise ApiError(400, f"malformed JSON body ({e})", "body") from None
    if not isinstance(body, dict):
        raise ApiError(400, f"the body must be a JSON object, got {type(body).__name__}", "body")
    return body


def check_keys(body: dict[str, Any], allowed: Iterable[str]) -> None:
    allowed = list(allowed)
    for key in body:
        if key not in allowed:
            raise ApiError(400, f"unknown field {key!r}; valid: {', '.join(allowed)}", key)


def number(body: dict[str, Any], key: str, lo: float, hi: float, unit: str = "", label: str | None = None) -> float | None:
    """A finite number in [lo, hi], or None where the field is missing or null. Errors name the
    field as the player sees it (``label``, default the key) and give the range in ``unit``; the
    JSON's ``field`` is the key, for the page to mark."""
    if key not in body or body[key] is None:
        return None
    name = label or key
    x = body[key]
    u = f" {unit}" if unit else ""
    if isinstance(x, bool) or not isinstance(x, (int, float)):
        raise ApiError(400, f"{name}: expected a number of{u or ' units'} ({lo:g} .. {hi:g}), got {json.dumps(x)[:40]}", key)
    x = float(x)
    if not math.isfinite(x):
        raise ApiError(400, f"{name}: {x} is not a finite number", key)
    if not lo <= x <= hi:
        raise ApiError(400, f"{name}: {x:g}{u} is outside {lo:g} .. {hi:g}{u}", key)
    return x


def text(body: dict[str, Any], key: str, max_len: int, default: str) -> str:
    if key not in body or body[key] is None:
        return default
    x = body[key]
    if not isinstance(x, str):
        raise ApiError(400, f"{key}: expected a string, got {json.dumps(x)[:40]}", key)
    x = " ".join(x.split())
    if not x:
        return default
    if len(x) > max_len or not x.isprintable():
        raise ApiError(400, f"{key}: at most {max_len} printable characters", key)
    return x


def choice(body: dict[str, Any], key: str, valid: Iterable[str], default: str | None) -> str | None:
    valid = list(valid)
    if key not in body or body[key] is None:
        return default
    x = body[key]
    if not isinstance(x, str) or x not in valid:
        raise ApiError(400, f"{key}: unknown {key} {json.dumps(x)[:40]}; valid: {', '.join(valid)}", key)
    return x


def jsonable(x: Any) -> Any:
    """JSON has no NaN or Infinity (none is expected in an answer): they become null; tuples lists."""
    if isinstance(x, dict):
        return {k: jsonable(v) for k, v in x.items()}
    if isinstance(x, (tuple, list)):
        return [jsonable(v) for v in x]
    if isinstance(x, float):
        return x if math.isfinite(x) else None
    return x
