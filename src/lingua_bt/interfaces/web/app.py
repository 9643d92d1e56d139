"""The web viewer: a Starlette app over one ``ServedRobot`` (``lingua serve``).

The page is a thin client: every view it draws has a JSON twin under ``/api`` (documented in
``docs/web-api.md``), and live updates arrive as server-sent events carrying snapshots.

Boundaries (``security``, ``serving``), all answered with one JSON error shape
``{"error": {"kind", "message"}}`` and a 4xx/5xx status (never a traceback, never a crash):

* request bodies are capped (``max_body`` bytes, default 4 KB), must arrive within a time limit,
  and must be a JSON object with a ``text`` string, sent as ``application/json`` (which a
  cross-site HTML form cannot send without a CORS preflight we never grant);
* posts are rate limited per client address (a token bucket; proxies are not trusted unless
  told), and the robot's command queue is bounded ("busy" past it);
* the ``Host`` header is checked when serving on loopback; beyond loopback every request needs the
  access token;
* the page's Content-Security-Policy allows only our own scripts and styles, and the page puts user
  text into the DOM with ``textContent`` only.

Views are cut from the robot's latest ``Picture`` (already encoded JSON): no handler touches the
session, and no handler encodes a snapshot again.
"""

from __future__ import annotations

import asyncio
import contextlib
import logging
from collections.abc import AsyncIterator
from pathlib import Path
from typing import Any

import anyio
from sse_starlette.sse import EventSourceResponse
from starlette.applications import Starlette
from starlette.exceptions import HTTPException
from starlette.middleware import Middleware
from starlette.requests import Request
from starlette.responses import FileResponse, Response
from starlette.routing import Mount, Route
from starlette.staticfiles import StaticFiles

from lingua_bt.errors import LinguaError
from lingua_bt.interfaces.web.robot import Busy, ServedRobot
from lingua_bt.interfaces.web.security import (
    LOOPBACK_HOSTS,
    MAX_BODY,
    ApiError,
    Exposure,
    Guard,
    RateLimiter,
    error_response,
    read_text,
)
from lingua_bt.interfaces.web.snapshot import encode, obj

STATIC = Path(__file__).parent / "static"
MAX_LINES = 1000  # transcript lines per /api/transcript answer
EVENT_INTERVAL_S = 0.1  # each stream gets at most 10 snapshots a second, always the newest
CSP = (
    "default-src 'self'; script-src 'self'; style-src 'self'; img-src 'self' data:; "
    "connect-src 'self'; object-src 'none'; base-uri 'none'; frame-ancestors 'none'"
)
log = logging.getLogger(__name__)

__all__ = ["LOOPBACK_HOSTS", "RateLimiter", "allowed_hosts_for", "create_app", "serve"]


def json_text(text: str, status: int = 200) -> Response:
    return Response(text.encode("utf-8", "replace"), status, media_type="application/json")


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
    token: str | None = None,
    run_loop: bool = True,
) -> Starlette:
    """The app for one served robot. ``run_loop=False`` leaves ticking to the caller (tests step
    the robot by hand for determinism)."""
    limiter = limiter if limiter is not None else RateLimiter()
    shutdown = anyio.Event()

    def guard(request: Request) -> None:
        client = request.client.host if request.client else "?"
        if not limiter.allow(client):
            raise ApiError(429, "TooManyRequests", "Too many messages; wait a moment.")

    def timeline_info() -> list[tuple[str, str]]:
        bounds = robot.timeline.bounds()
        return [
            ("length", str(len(robot.timeline))),
            ("capacity", str(robot.timeline.capacity)),
            ("first", encode(bounds[0] if bounds else None)),
            ("last", encode(bounds[1] if bounds else None)),
        ]

    # --- pages ------------------------------------------------------------------------------
    async def page(request: Request) -> Response:
        return FileResponse(STATIC / "index.html", media_type="text/html")

    # --- views ------------------------------------------------------------------------------
    async def state(request: Request) -> Response:
        return json_text(robot.latest.with_members([("timeline", obj(timeline_info()))]))

    async def tree(request: Request) -> Response:
        return json_text(
            robot.latest.view("tick", "tree", "notation", "running_path", "nodes", "busy")
        )

    async def world(request: Request) -> Response:
        pic = robot.latest
        return json_text('{"tick":' + str(pic.tick) + "," + pic.world()[1:])

    async def methods(request: Request) -> Response:
        return json_text(robot.latest.view("tick", "methods"))

    async def btcpp(request: Request) -> Response:
        """The running tree, or ``?method=NAME``, as a BehaviorTree.CPP v4 file to download."""
        from lingua_bt.interop.export import ExportError, export_methods, export_tree

        label = request.query_params.get("method")

        def export(session: Any) -> tuple[str, str] | None:  # on the tick thread, between ticks
            methods, kb = session.methods, session.domain.kb
            if label is None:
                return export_tree(session.root, methods, kb, strict=False), "tree"
            if methods.overloads(label):
                return export_methods(methods, kb, methods.overloads(label)), label
            return None

        try:
            exported = await robot.call(export)
        except ExportError as err:
            raise ApiError(400, err.kind, err.message) from None
        except Busy as err:
            raise ApiError(503, "Busy", str(err)) from None
        if exported is None:
            raise ApiError(404, "NotFound", f"No method {label!r}.")
        text, filename = exported
        disposition = f'attachment; filename="{filename}.btcpp.xml"'
        return Response(
            text, media_type="application/xml", headers={"Content-Disposition": disposition}
        )

    async def transcript(request: Request) -> Response:
        since = max(0, int_param(request, "since", 0))
        limit = min(MAX_LINES, max(1, int_param(request, "limit", MAX_LINES)))
        lines = robot.lines[since : since + limit]  # the append-only log, encoded once per line
        total = len(robot.lines)
        return json_text(
            obj(
                [
                    ("tick", str(robot.latest.tick)),
                    ("total", str(total)),
                    ("lines", "[" + ",".join(lines) + "]"),
                ]
            )
        )

    async def timeline(request: Request) -> Response:
        since = int_param(request, "since", -1)
        return json_text(obj([*timeline_info(), ("ticks", encode(robot.timeline.index(since)))]))

    async def timeline_at(request: Request) -> Response:
        tick = request.path_params["tick"]
        pic = robot.timeline.at(tick) if tick <= robot.latest.tick else None
        if pic is None:
            raise ApiError(
                404,
                "NotFound",
                f"No snapshot kept for tick {tick} (the timeline holds only recent ticks).",
            )
        return json_text(pic.encoded)

    async def health(request: Request) -> Response:
        report = robot.health()
        return json_text(encode(report), 200 if report["ok"] else 503)

    # --- talking ----------------------------------------------------------------------------
    async def say(request: Request) -> Response:
        guard(request)
        text = await read_text(request, max_body)
        if text.startswith("@"):
            raise ApiError(400, "BadRequest", "Directives go to /api/directive.")
        try:
            tick = robot.say(text)
        except Busy as err:
            raise ApiError(503, "Busy", str(err)) from None
        return json_text(obj([("accepted", "true"), ("tick", str(tick))]), 202)

    async def directive(request: Request) -> Response:
        guard(request)
        text = await read_text(request, max_body)
        if not text.startswith("@"):
            raise ApiError(
                400, "BadRequest", "A directive starts with @, e.g. @spawn block color=red on=table"
            )
        try:
            note = await robot.directive(text)
        except LinguaError as err:
            raise ApiError(400, err.kind, err.message) from None
        except Busy as err:
            raise ApiError(503, "Busy", str(err)) from None
        return json_text(
            obj([("accepted", "true"), ("note", encode(note)), ("tick", str(robot.latest.tick))])
        )

    # --- live -------------------------------------------------------------------------------
    async def events(request: Request) -> Response:
        limit = int_param(request, "limit", 0)  # 0: stream until the client goes away

        async def stream() -> AsyncIterator[bytes]:
            queue = robot.subscribe()
            sent = 0
            try:
                while not limit or sent < limit:
                    pic = await queue.get()
                    while not queue.empty():  # a reader slower than the robot gets the newest
                        pic = queue.get_nowait()
                    yield pic.event  # framed once for every stream
                    sent += 1
                    await asyncio.sleep(EVENT_INTERVAL_S)  # paced: the page redraws 10x a second
            finally:
                robot.unsubscribe(queue)  # the tab went away; the robot goes on

        return EventSourceResponse(
            stream(), ping=15, shutdown_event=shutdown, headers={"Cache-Control": "no-store"}
        )

    # --- errors -----------------------------------------------------------------------------
    async def api_error(request: Request, exc: Exception) -> Response:
        assert isinstance(exc, ApiError)
        response = error_response(exc.status, exc.kind, exc.message)
        if exc.status in (408, 413):  # the body was not read to its end: the connection is done
            response.headers["connection"] = "close"
        return response

    async def http_error(request: Request, exc: Exception) -> Response:
        assert isinstance(exc, HTTPException)
        kind = {404: "NotFound", 405: "MethodNotAllowed"}.get(exc.status_code, "HTTPError")
        return error_response(exc.status_code, kind, str(exc.detail))

    async def internal_error(request: Request, exc: Exception) -> Response:
        log.error("request %s %s failed", request.method, request.url.path, exc_info=exc)
        return error_response(
            500, "Internal", f"Something went wrong inside ({type(exc).__name__})."
        )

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
    if allowed_hosts or token:
        middleware.insert(0, Middleware(Guard, allowed_hosts=allowed_hosts, token=token))
    app = Starlette(
        routes=routes,
        middleware=middleware,
        lifespan=lifespan,
        exception_handlers={
            ApiError: api_error,
            HTTPException: http_error,
            Exception: internal_error,
        },
    )
    app.state.robot = robot
    return app


def int_param(request: Request, name: str, default: int) -> int:
    raw = request.query_params.get(name)
    if raw is None or raw == "":
        return default
    try:
        value = int(raw)
    except ValueError:
        raise ApiError(400, "BadRequest", f"?{name}= must be an integer, not {raw!r}.") from None
    if abs(value) > 10**12:
        raise ApiError(400, "BadRequest", f"?{name}= is out of range.")
    return value


def allowed_hosts_for(host: str) -> list[str] | None:
    """Host-header check when serving on loopback (a DNS-rebinding guard); none otherwise."""
    return Exposure(host).allowed_hosts()


def serve(
    session: Any,
    host: str = "127.0.0.1",
    port: int = 8000,
    rate_hz: float = 20.0,
    exposure: Exposure | None = None,
) -> None:  # pragma: no cover - exercised by the CLI by hand
    """Run the viewer until interrupted (``lingua serve``)."""
    import uvicorn

    from lingua_bt.interfaces.web.serving import config, raise_fd_limit

    exposure = exposure or Exposure.for_host(host)
    raise_fd_limit()
    robot = ServedRobot(session, rate_hz=rate_hz)
    app = create_app(robot, allowed_hosts=exposure.allowed_hosts(), token=exposure.token)
    uvicorn.Server(config(app, exposure, port)).run()
