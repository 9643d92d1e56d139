"""The web viewer: a Starlette app over one ``ServedRobot`` (``lingua serve``).

The page is a thin client: every view it draws has a JSON twin under ``/api`` (documented in
``docs/web-api.md``), and live updates arrive as server-sent events carrying whole snapshots.

Boundaries, all enforced here and answered with one JSON error shape
``{"error": {"kind", "message"}}`` and a 4xx status (never a traceback, never a crash):

* request bodies are capped (``max_body`` bytes, default 4 KB) and must be a JSON object with a
  ``text`` string, sent as ``application/json`` (which a cross-site HTML form cannot send without
  a CORS preflight we never grant);
* posts are rate limited per client address (a token bucket);
* the ``Host`` header is checked when serving on loopback, so a rebinding DNS name cannot reach it;
* the page's Content-Security-Policy allows only our own scripts and styles, and the page puts user
  text into the DOM with ``textContent`` only.
"""

from __future__ import annotations

import contextlib
import json
import time
from collections.abc import AsyncIterator
from pathlib import Path
from typing import Any

import anyio
from sse_starlette.sse import EventSourceResponse
from starlette.applications import Starlette
from starlette.exceptions import HTTPException
from starlette.middleware import Middleware
from starlette.middleware.trustedhost import TrustedHostMiddleware
from starlette.requests import Request
from starlette.responses import FileResponse, JSONResponse, Response
from starlette.routing import Mount, Route
from starlette.staticfiles import StaticFiles

from lingua_bt.errors import LinguaError
from lingua_bt.interfaces.web.robot import ServedRobot

STATIC = Path(__file__).parent / "static"
MAX_BODY = 4096
MAX_TEXT = 1000
LOOPBACK_HOSTS = ["127.0.0.1", "localhost", "[::1]", "::1"]
CSP = (
    "default-src 'self'; script-src 'self'; style-src 'self'; img-src 'self' data:; "
    "connect-src 'self'; object-src 'none'; base-uri 'none'; frame-ancestors 'none'"
)


class ApiError(Exception):
    """A request we refuse, with the status and the JSON error it gets."""

    def __init__(self, status: int, kind: str, message: str) -> None:
        super().__init__(message)
        self.status, self.kind, self.message = status, kind, message


def error_response(status: int, kind: str, message: str) -> JSONResponse:
    return JSONResponse({"error": {"kind": kind, "message": message}}, status_code=status)


class RateLimiter:
    """A token bucket per client: ``burst`` posts at once, refilled at ``per_second``."""

    def __init__(self, per_second: float = 5.0, burst: int = 10) -> None:
        self.per_second, self.burst = per_second, burst
        self._buckets: dict[str, tuple[float, float]] = {}

    def allow(self, client: str) -> bool:
        now = time.monotonic()
        tokens, last = self._buckets.get(client, (float(self.burst), now))
        tokens = min(float(self.burst), tokens + (now - last) * self.per_second)
        if len(self._buckets) > 10_000:  # bounded memory even if addresses churn
            self._buckets.clear()
        if tokens < 1.0:
            self._buckets[client] = (tokens, now)
            return False
        self._buckets[client] = (tokens - 1.0, now)
        return True


async def read_text(request: Request, max_body: int) -> str:
    """The ``text`` of a posted ``{"text": ...}``, read with a size cap, or an ``ApiError``."""
    if request.headers.get("content-type", "").split(";")[0].strip() != "application/json":
        raise ApiError(415, "UnsupportedMediaType", "Send the body as application/json.")
    declared = request.headers.get("content-length")
    if declared is not None and declared.isdigit() and int(declared) > max_body:
        raise ApiError(413, "TooLarge", f"The body is over {max_body} bytes.")
    body = bytearray()
    async for chunk in request.stream():  # a lying or missing Content-Length is capped too
        body.extend(chunk)
        if len(body) > max_body:
            raise ApiError(413, "TooLarge", f"The body is over {max_body} bytes.")
    try:
        data = json.loads(body.decode("utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as err:
        raise ApiError(400, "MalformedJSON", f"The body is not valid JSON ({err}).") from None
    if not isinstance(data, dict) or not isinstance(data.get("text"), str):
        raise ApiError(400, "BadRequest", 'Send a JSON object like {"text": "pick up the block"}.')
    text = " ".join(data["text"].split())  # newlines and tabs become single spaces
    if not text:
        raise ApiError(400, "BadRequest", "The text is empty.")
    if len(text) > MAX_TEXT:
        raise ApiError(413, "TooLarge", f"The text is over {MAX_TEXT} characters.")
    return text


class SecurityHeaders:
    """Plain ASGI middleware adding security headers (it never buffers, so the event stream
    passes through untouched); pages also get the Content-Security-Policy."""

    def __init__(self, app: Any) -> None:
        self.app = app

    async def __call__(self, scope: Any, receive: Any, send: Any) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        is_page = not scope["path"].startswith("/api/")

        async def send_with_headers(message: Any) -> None:
            if message["type"] == "http.response.start":
                headers = list(message.get("headers", []))
                headers += [
                    (b"x-content-type-options", b"nosniff"),
                    (b"referrer-policy", b"no-referrer"),
                ]
                if is_page:
                    headers.append((b"content-security-policy", CSP.encode()))
                message = {**message, "headers": headers}
            await send(message)

        await self.app(scope, receive, send_with_headers)


def create_app(
    robot: ServedRobot,
    *,
    max_body: int = MAX_BODY,
    limiter: RateLimiter | None = None,
    allowed_hosts: list[str] | None = None,
    run_loop: bool = True,
) -> Starlette:
    """The app for one served robot. ``run_loop=False`` leaves ticking to the caller (tests step
    the robot by hand for determinism)."""
    limiter = limiter or RateLimiter()
    shutdown = anyio.Event()

    def guard(request: Request) -> None:
        client = request.client.host if request.client else "?"
        if not limiter.allow(client):
            raise ApiError(429, "TooManyRequests", "Too many messages; wait a moment.")

    # --- pages ------------------------------------------------------------------------------
    async def page(request: Request) -> Response:
        return FileResponse(STATIC / "index.html", media_type="text/html")

    # --- views ------------------------------------------------------------------------------
    async def state(request: Request) -> Response:
        bounds = robot.timeline.bounds()
        return JSONResponse(
            {
                **robot.latest,
                "timeline": {
                    "length": len(robot.timeline),
                    "capacity": robot.timeline.capacity,
                    "first": bounds[0] if bounds else None,
                    "last": bounds[1] if bounds else None,
                },
            }
        )

    async def tree(request: Request) -> Response:
        s = robot.latest
        return JSONResponse(
            {k: s[k] for k in ("tick", "tree", "notation", "running_path", "nodes", "busy")}
        )

    async def world(request: Request) -> Response:
        return JSONResponse({"tick": robot.latest["tick"], **robot.latest["world"]})

    async def methods(request: Request) -> Response:
        return JSONResponse({"tick": robot.latest["tick"], "methods": robot.latest["methods"]})

    async def btcpp(request: Request) -> Response:
        """The running tree, or ``?method=NAME``, as a BehaviorTree.CPP v4 file to download."""
        from lingua_bt.interop.export import ExportError, export_methods, export_tree

        session, label = robot.session, request.query_params.get("method")
        methods, kb = session.methods, session.domain.kb
        try:
            if label is None:
                text, filename = export_tree(session.root, methods, kb, strict=False), "tree"
            elif methods.overloads(label):
                text, filename = export_methods(methods, kb, methods.overloads(label)), label
            else:
                raise ApiError(404, "NotFound", f"No method {label!r}.")
        except ExportError as err:
            raise ApiError(400, err.kind, err.message) from None
        disposition = f'attachment; filename="{filename}.btcpp.xml"'
        return Response(
            text, media_type="application/xml", headers={"Content-Disposition": disposition}
        )

    async def transcript(request: Request) -> Response:
        since = int_param(request, "since", 0)
        lines = robot.latest["transcript"]
        return JSONResponse(
            {"tick": robot.latest["tick"], "total": len(lines), "lines": lines[max(0, since) :]}
        )

    async def timeline(request: Request) -> Response:
        since = int_param(request, "since", -1)
        bounds = robot.timeline.bounds()
        return JSONResponse(
            {
                "length": len(robot.timeline),
                "capacity": robot.timeline.capacity,
                "first": bounds[0] if bounds else None,
                "last": bounds[1] if bounds else None,
                "ticks": robot.timeline.index(since),
            }
        )

    async def timeline_at(request: Request) -> Response:
        tick = request.path_params["tick"]
        snap = robot.timeline.at(tick) if tick <= robot.session.ticks else None
        if snap is None:
            raise ApiError(
                404,
                "NotFound",
                f"No snapshot kept for tick {tick} (the timeline holds only recent ticks).",
            )
        return JSONResponse(snap)

    async def health(request: Request) -> Response:
        return JSONResponse({"ok": True, **robot.rate()})

    # --- talking ----------------------------------------------------------------------------
    async def say(request: Request) -> Response:
        guard(request)
        text = await read_text(request, max_body)
        if text.startswith("@"):
            raise ApiError(400, "BadRequest", "Directives go to /api/directive.")
        return JSONResponse({"accepted": True, "tick": robot.say(text)}, status_code=202)

    async def directive(request: Request) -> Response:
        guard(request)
        text = await read_text(request, max_body)
        if not text.startswith("@"):
            raise ApiError(
                400, "BadRequest", "A directive starts with @, e.g. @spawn block color=red on=table"
            )
        try:
            note = robot.directive(text)
        except LinguaError as err:
            raise ApiError(400, err.kind, err.message) from None
        return JSONResponse({"accepted": True, "note": note, "tick": robot.session.ticks})

    # --- live -------------------------------------------------------------------------------
    async def events(request: Request) -> Response:
        limit = int_param(request, "limit", 0)  # 0: stream until the client goes away

        async def stream() -> AsyncIterator[dict[str, Any]]:
            queue = robot.subscribe()
            sent = 0
            try:
                while not limit or sent < limit:
                    snap = await queue.get()
                    yield {
                        "event": "snapshot",
                        "id": str(snap["tick"]),
                        "data": json.dumps(snap, separators=(",", ":")),
                    }
                    sent += 1
            finally:
                robot.unsubscribe(queue)  # the tab went away; the robot goes on

        return EventSourceResponse(
            stream(), ping=15, shutdown_event=shutdown, headers={"Cache-Control": "no-store"}
        )

    # --- errors -----------------------------------------------------------------------------
    async def api_error(request: Request, exc: Exception) -> Response:
        assert isinstance(exc, ApiError)
        return error_response(exc.status, exc.kind, exc.message)

    async def http_error(request: Request, exc: Exception) -> Response:
        assert isinstance(exc, HTTPException)
        kind = {404: "NotFound", 405: "MethodNotAllowed"}.get(exc.status_code, "HTTPError")
        return error_response(exc.status_code, kind, str(exc.detail))

    @contextlib.asynccontextmanager
    async def lifespan(app: Starlette) -> AsyncIterator[None]:
        if run_loop:
            robot.start()
        try:
            yield
        finally:
            shutdown.set()
            await robot.stop()

    routes = [
        Route("/", page),
        Route("/api/state", state),
        Route("/api/tree", tree),
        Route("/api/world", world),
        Route("/api/methods", methods),
        Route("/api/btcpp", btcpp),
        Route("/api/transcript", transcript),
        Route("/api/timeline", timeline),
        Route("/api/timeline/{tick:int}", timeline_at),
        Route("/api/health", health),
        Route("/api/say", say, methods=["POST"]),
        Route("/api/directive", directive, methods=["POST"]),
        Route("/api/events", events),
        Mount("/static", StaticFiles(directory=STATIC), name="static"),
    ]
    middleware = [Middleware(SecurityHeaders)]
    if allowed_hosts:
        middleware.insert(0, Middleware(TrustedHostMiddleware, allowed_hosts=allowed_hosts))
    app = Starlette(
        routes=routes,
        middleware=middleware,
        lifespan=lifespan,
        exception_handlers={ApiError: api_error, HTTPException: http_error},
    )
    app.state.robot = robot
    return app


def int_param(request: Request, name: str, default: int) -> int:
    raw = request.query_params.get(name)
    if raw is None or raw == "":
        return default
    try:
        return int(raw)
    except ValueError:
        raise ApiError(400, "BadRequest", f"?{name}= must be an integer, not {raw!r}.") from None


def allowed_hosts_for(host: str) -> list[str] | None:
    """Host-header check when serving on loopback (a DNS-rebinding guard); none otherwise."""
    return LOOPBACK_HOSTS if host in ("127.0.0.1", "localhost", "::1") else None


def serve(
    session: Any, host: str = "127.0.0.1", port: int = 8000, rate_hz: float = 20.0
) -> None:  # pragma: no cover - exercised by the CLI by hand
    """Run the viewer until interrupted (``lingua serve``)."""
    import uvicorn

    robot = ServedRobot(session, rate_hz=rate_hz)
    app = create_app(robot, allowed_hosts=allowed_hosts_for(host))
    uvicorn.run(app, host=host, port=port, log_level="warning")
