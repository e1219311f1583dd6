"""``teachbot serve``: the shared agent as a local HTTP + WebSocket service with a live view.

Routes (docs/interfaces.md):
``POST /utterances`` (JSON ``{"text"}`` or a WAV body), ``POST /frames``
(PNG/JPEG, through perception), ``POST /views?interaction=show|point``, ``GET /objects``,
``GET /objects/{label}/thumbnail``, ``PATCH /objects/{label}`` (rename), ``DELETE
/objects/{label}``, ``GET /health``, ``GET /state``, ``GET /frames/latest`` (the overlay),
WebSocket ``/events``, the live view at ``/`` and the OpenAPI schema at ``/openapi.json``.
Bad requests get 4xx with ``{"error"}`` and change nothing; a page from another origin may
not post, patch or delete, nor open the WebSocket (403). With a token every route but
``/``, ``/static``, ``/health`` and ``/openapi.json`` needs ``Authorization: Bearer TOKEN``
(the WebSocket also takes ``?token=``, since browsers cannot set its headers).
"""

import asyncio
import contextlib
import hashlib
import hmac
import json
import logging
import socket
import time
from collections.abc import AsyncIterator, Callable
from concurrent.futures import Future
from pathlib import Path
from typing import Any

from fastapi import Depends, FastAPI, Query, Request, WebSocket, WebSocketDisconnect
from fastapi.exceptions import RequestValidationError
from fastapi.responses import FileResponse, JSONResponse, Response
from fastapi.staticfiles import StaticFiles
from starlette.concurrency import run_in_threadpool
from starlette.exceptions import HTTPException
from starlette.types import ASGIApp

from teachbot.agent.service.guard import (
    MAX_HEADERS,
    Guard,
    Hosts,
    allowed_hosts,
    is_loopback,
    same_origin,
)
from teachbot.agent.service.inputs import BadRequest, ServiceError, Timing, check_text
from teachbot.agent.service.shared import SharedAgent
from teachbot.common import TeachbotError, __version__
from teachbot.memory.persistence import MemoryUnavailableError
from teachbot.perception.events import InteractionKind

__all__ = [
    "HEADER_TIMEOUT",
    "MAX_BODY",
    "MAX_HEADERS",
    "MAX_JSON",
    "allowed_hosts",
    "create_app",
    "is_loopback",
    "open_socket",
    "serve",
    "server_config",
]

log = logging.getLogger(__name__)

#: Largest image or WAV body (a 2-minute 16-bit mono 48 kHz WAV is 11.5 MB).
MAX_BODY = 16 * 1024 * 1024
#: Largest JSON body.
MAX_JSON = 64 * 1024
#: Seconds a connection may take to send its request line and headers (slow-header clients
#: are closed; a robot's client sends them in one packet).
HEADER_TIMEOUT = 10.0
#: Seconds an idle keep-alive connection is kept (uvicorn's default).
KEEP_ALIVE = 5.0
_STATIC = Path(__file__).parent / "static"
_EVENT_QUEUE = 256

_TURN_EXAMPLE = {
    "intent": "teach",
    "label": "red block",
    "reply": "OK, this is a red block.",
    "answer": None,
    "state": "idle",
    "event": "utterance",
    "time": 12.4,
    "heard": "this is the red block",
    "mode": "teach",
    "interaction": None,
    "changes": [{"op": "learn", "label": "red block", "old_label": None, "views": 1}],
    "errors": [],
}
_TURN: dict[int | str, dict[str, Any]] = {
    200: {
        "description": "the turn's result",
        "content": {"application/json": {"example": _TURN_EXAMPLE}},
    }
}
_ERRORS: dict[int | str, dict[str, Any]] = {
    c: {"description": d, "content": {"application/json": {"example": {"error": d}}}}
    for c, d in (
        (400, "bad request"),
        (401, "missing or wrong bearer token"),
        (404, "unknown object"),
        (413, "body too large"),
        (415, "unsupported body type"),
    )
}


def _digest(text: str) -> bytes:
    return hashlib.sha256(text.encode("utf-8")).digest()


async def _answer(start: Callable[[Timing], Future[Any]]) -> JSONResponse:
    """Await an agent call's future on the event loop (no thread waits for it) and answer it
    with ``Server-Timing: queue;dur=MS, agent;dur=MS``: the wait behind other turns and the
    turn itself, apart from the time the HTTP layer and the network take."""
    timing = Timing()
    out = await asyncio.wrap_future(start(timing))
    return _turn_response(out, timing.header())


#: What a turn refused by an unreachable fleet memory answers, with HTTP 503.
UNAVAILABLE = (
    "the shared memory's server is out of reach: nothing was learned or changed "
    "(recognition goes on from this robot's replica; try again when GET /ready is 200)"
)


def _turn_response(out: dict[str, Any], timing: str) -> JSONResponse:
    """A turn's answer: 200, or 503 with ``{"error", ...the turn}`` when the dialogue had to
    refuse a memory change because the fleet's server is out of reach (the robot said so)."""
    refused = any(d.get("action") == "memory_unavailable" for d in out.get("decisions") or ())
    if refused:
        out = {"error": UNAVAILABLE, **out, "errors": [*out.get("errors", []), UNAVAILABLE]}
        headers = {"Server-Timing": timing, "Retry-After": "5"}
        return JSONResponse(out, status_code=503, headers=headers)
    return JSONResponse(out, headers={"Server-Timing": timing})


#: ``?time=SECONDS``: when the event happened on the service's session clock (``GET /state``
#: gives ``now``), as a robot stamps a frame with its capture time; default: when it arrived.
_TIME = Query(None, alias="time", description="event time, session seconds (GET /state: now)")


def create_app(
    service: SharedAgent,
    token: str | None = None,
    wyoming: str | None = None,
    hosts: "Hosts | None" = None,
) -> FastAPI:
    """The FastAPI app for ``service`` (set up and closed by the app's lifespan). With
    ``wyoming`` (a ``tcp://`` or ``unix://`` URI) a Wyoming server runs beside it on the same
    agent, so a voice pipeline's spoken teach meets the frames the camera posts here; the URI
    it listens on is ``app.state.wyoming`` once started. ``hosts``: the ``Host`` names a
    request may carry (:func:`allowed_hosts` of the listening address; default loopback's)."""
    expected = _digest(token) if token else None
    subscribers: set[asyncio.Queue[dict[str, Any]]] = set()

    @contextlib.asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        loop = asyncio.get_running_loop()

        def hand_over(message: dict[str, Any]) -> None:
            loop.call_soon_threadsafe(_broadcast, message)

        def _broadcast(message: dict[str, Any]) -> None:
            for q in list(subscribers):
                if q.full():  # a slow viewer loses its oldest event, never the agent's time
                    q.get_nowait()
                q.put_nowait(message)

        await run_in_threadpool(service.setup)
        service.listeners.append(hand_over)
        voice = None
        try:
            if wyoming is not None:
                from teachbot.agent.service.wyoming import start_wyoming

                voice, app.state.wyoming = await start_wyoming(wyoming, service)
            yield
        finally:
            if voice is not None:
                await voice.stop()
            service.listeners.remove(hand_over)
            await run_in_threadpool(service.close)

    app = FastAPI(
        title="teachbot",
        summary="Teach a robot new objects by pointing, showing and speaking.",
        version=__version__,
        docs_url=None,  # Swagger UI loads its scripts from the internet
        redoc_url=None,
        lifespan=lifespan,
    )

    def error(status: int, message: str) -> JSONResponse:
        from teachbot.memory.pg_connection import redact

        return JSONResponse({"error": redact(message)}, status_code=status)

    @app.exception_handler(ServiceError)
    async def _service_error(request: Request, exc: ServiceError) -> JSONResponse:
        return error(exc.status, str(exc))

    @app.exception_handler(MemoryUnavailableError)
    async def _unavailable(request: Request, exc: MemoryUnavailableError) -> JSONResponse:
        response = error(503, str(exc))
        response.headers["Retry-After"] = "5"
        return response

    @app.exception_handler(TeachbotError)
    async def _teachbot_error(request: Request, exc: TeachbotError) -> JSONResponse:
        return error(400, str(exc))

    @app.exception_handler(HTTPException)
    async def _http_error(request: Request, exc: HTTPException) -> JSONResponse:
        return JSONResponse(
            {"error": str(exc.detail)}, status_code=exc.status_code, headers=exc.headers
        )

    @app.exception_handler(RequestValidationError)
    async def _invalid(request: Request, exc: RequestValidationError) -> JSONResponse:
        parts = [
            f"{'.'.join(str(p) for p in e.get('loc', ()))}: {e.get('msg', 'invalid')}"
            for e in exc.errors()
        ]
        return error(422, "; ".join(parts) or "invalid request")

    def authorised(header: str | None) -> bool:
        if expected is None:
            return True
        scheme, _, given = (header or "").partition(" ")
        return scheme.lower() == "bearer" and hmac.compare_digest(_digest(given.strip()), expected)

    async def auth(request: Request) -> None:  # async: FastAPI runs a sync one on a thread
        if not authorised(request.headers.get("authorization")):
            raise HTTPException(
                401, "missing or wrong bearer token", {"WWW-Authenticate": "Bearer"}
            )

    app.add_middleware(Guard, hosts=hosts or allowed_hosts("127.0.0.1"))
    guarded = [Depends(auth)]

    async def body(request: Request, limit: int) -> bytes:
        declared = request.headers.get("content-length")
        if declared is not None and declared.isdigit() and int(declared) > limit:
            raise HTTPException(413, f"body of {declared} bytes; at most {limit}")
        chunks: list[bytes] = []
        size = 0
        async for chunk in request.stream():
            size += len(chunk)
            if size > limit:
                raise HTTPException(413, f"body over {limit} bytes")
            chunks.append(chunk)
        data = b"".join(chunks)
        if not data:
            raise BadRequest("empty body")
        return data

    @app.get("/", include_in_schema=False)
    async def index() -> FileResponse:
        return FileResponse(_STATIC / "index.html", media_type="text/html")

    app.mount("/static", StaticFiles(directory=_STATIC), name="static")

    @app.get(
        "/health",
        summary="liveness",
        responses={200: {"content": {"application/json": {"example": {"ok": True}}}}},
    )
    async def health() -> dict[str, bool]:
        return {"ok": True}

    @app.get(
        "/ready",
        summary="readiness: models loaded, memory writable, perception processes alive",
        responses={503: {"description": "not ready; each check says why"}},
    )
    async def ready() -> JSONResponse:
        ok, checks = service.ready()  # from what is known: no queue behind turns
        return JSONResponse({"ready": ok, "checks": checks}, status_code=200 if ok else 503)

    @app.get(
        "/history",
        summary="the recent turns and memory changes, oldest first (the live view's transcript)",
        dependencies=guarded,
    )
    async def history() -> JSONResponse:
        return JSONResponse(service.history())

    @app.post(
        "/utterances",
        summary='what the person said: JSON {"text"} or a WAV body through the configured ASR',
        dependencies=guarded,
        responses={**_TURN, **_ERRORS},
        openapi_extra={
            "requestBody": {
                "required": True,
                "content": {
                    "application/json": {
                        "schema": {
                            "type": "object",
                            "required": ["text"],
                            "properties": {"text": {"type": "string", "maxLength": 2000}},
                        }
                    },
                    "audio/wav": {"schema": {"type": "string", "format": "binary"}},
                },
            }
        },
    )
    async def utterances(request: Request) -> Any:
        kind = request.headers.get("content-type", "").split(";")[0].strip().lower()
        if kind == "application/json" or kind.endswith("+json"):
            payload = _json_body(await body(request, MAX_JSON))
            if (
                not isinstance(payload, dict)
                or set(payload) - {"text", "time"}
                or "text" not in payload
            ):
                raise BadRequest('the JSON body must be {"text": "..."} (and "time", optional)')
            text, at = payload["text"], payload.get("time")
            return await _answer(lambda timing: service.submit_say(text, timing, at))
        if kind in (
            "audio/wav",
            "audio/x-wav",
            "audio/wave",
            "audio/vnd.wave",
            "application/octet-stream",
            "",
        ):
            from teachbot.agent.service.inputs import decode_wav

            t0 = time.perf_counter()
            received = service.now()  # the speech ended before its upload began
            data = await body(request, MAX_BODY)
            samples = await run_in_threadpool(decode_wav, data)
            t1 = time.perf_counter()
            out = await run_in_threadpool(service.hear_audio, samples, received)
            t2 = time.perf_counter()
            timing = f"decode;dur={(t1 - t0) * 1e3:.2f}, hear;dur={(t2 - t1) * 1e3:.2f}"
            return _turn_response(out, timing)
        raise HTTPException(
            415, f"POST /utterances takes application/json or audio/wav, not {kind}"
        )

    image_body = {
        "requestBody": {
            "required": True,
            "content": {
                t: {"schema": {"type": "string", "format": "binary"}}
                for t in ("image/png", "image/jpeg")
            },
        }
    }

    async def image(request: Request) -> Any:
        from teachbot.agent.service.inputs import decode_image

        kind = request.headers.get("content-type", "").split(";")[0].strip().lower()
        if kind and kind not in (
            "image/png",
            "image/jpeg",
            "image/jpg",
            "application/octet-stream",
        ):
            raise HTTPException(415, f"the body must be a PNG or JPEG image, not {kind}")
        data = await body(request, MAX_BODY)
        return await run_in_threadpool(decode_image, data)

    @app.post(
        "/frames",
        summary="a whole camera frame: perception finds the interaction and the target",
        dependencies=guarded,
        responses={**_TURN, **_ERRORS},
        openapi_extra=image_body,
    )
    async def frames(
        request: Request,
        stream: str | None = Query(
            None,
            description="the camera stream this frame is the next frame of: tracked and "
            "smoothed with that stream's earlier frames; without it, a still",
        ),
        at: float | None = _TIME,
    ) -> Any:
        t0 = time.perf_counter()
        frame = await image(request)
        timing = Timing(decode_ms=(time.perf_counter() - t0) * 1e3)
        out = await run_in_threadpool(service.see_frame, frame, stream, timing, at)
        return _turn_response(out, timing.header())

    @app.post(
        "/views",
        summary="an object view that a gesture (show or point) selects",
        dependencies=guarded,
        responses={**_TURN, **_ERRORS},
        openapi_extra=image_body,
    )
    async def views(
        request: Request,
        interaction: str = Query("show", pattern="^(show|point)$"),
        at: float | None = _TIME,
    ) -> Any:
        view = await image(request)
        kind = InteractionKind(interaction)
        return await _answer(lambda timing: service.submit_view(view, kind, timing, at))

    @app.get("/objects", summary="the memory: [{label, views}]", dependencies=guarded)
    async def objects() -> Any:
        return JSONResponse(service.objects())  # a snapshot: no thread, no queue

    @app.get(
        "/objects/{label:path}/thumbnail",
        summary="the last learned view of an object (JPEG)",
        dependencies=guarded,
        response_class=Response,
        responses={200: {"content": {"image/jpeg": {}}}, 404: _ERRORS[404]},
    )
    async def thumbnail(label: str) -> Response:
        jpeg = await run_in_threadpool(service.thumbnail, label)
        return Response(jpeg, media_type="image/jpeg", headers={"Cache-Control": "no-store"})

    @app.delete(
        "/objects/{label:path}", summary="forget an object", dependencies=guarded, responses=_ERRORS
    )
    async def forget(label: str) -> Any:
        return await _answer(lambda timing: service.submit_forget(label, timing))

    @app.patch(
        "/objects/{label:path}",
        summary='rename an object: JSON {"label": NEW} (joins NEW if it is known)',
        dependencies=guarded,
        responses=_ERRORS,
        openapi_extra={
            "requestBody": {
                "required": True,
                "content": {
                    "application/json": {
                        "schema": {
                            "type": "object",
                            "required": ["label"],
                            "properties": {"label": {"type": "string"}},
                        }
                    }
                },
            }
        },
    )
    async def rename(label: str, request: Request) -> Any:
        payload = _json_body(await body(request, MAX_JSON))
        if not isinstance(payload, dict) or not isinstance(payload.get("label"), str):
            raise BadRequest('the JSON body must be {"label": "new name"}')
        new = payload["label"]
        return await _answer(lambda timing: service.submit_rename(label, new, timing))

    @app.get("/state", summary="dialogue state, latest frame, the memory", dependencies=guarded)
    async def state() -> Any:
        return JSONResponse(service.status())  # snapshots

    @app.get(
        "/frames/latest",
        summary="the latest frame with skeleton, hands, pointing ray and target drawn (JPEG)",
        dependencies=guarded,
        response_class=Response,
        responses={200: {"content": {"image/jpeg": {}}}, 404: _ERRORS[404]},
    )
    async def latest() -> Response:
        jpeg = await run_in_threadpool(service.overlay)
        return Response(jpeg, media_type="image/jpeg", headers={"Cache-Control": "no-store"})

    @app.websocket("/events")
    async def events(ws: WebSocket, token: str | None = None) -> None:
        header = ws.headers.get("authorization") or (f"Bearer {token}" if token else None)
        if not same_origin(ws.headers):
            refused = {"error": "cross-origin request refused (the live view is same-origin)"}
            await ws.send_denial_response(JSONResponse(refused, status_code=403))
            return
        if not authorised(header):
            denied = JSONResponse(
                {"error": "missing or wrong bearer token"},
                status_code=401,
                headers={"WWW-Authenticate": "Bearer"},
            )
            await ws.send_denial_response(denied)
            return
        await ws.accept()
        q: asyncio.Queue[dict[str, Any]] = asyncio.Queue(_EVENT_QUEUE)
        subscribers.add(q)
        receiver = asyncio.create_task(_drain(ws))
        try:
            while not receiver.done():
                getter = asyncio.create_task(q.get())
                done, _ = await asyncio.wait(
                    {getter, receiver}, return_when=asyncio.FIRST_COMPLETED
                )
                if getter not in done:
                    getter.cancel()
                    break
                await ws.send_json(getter.result())
        except (WebSocketDisconnect, RuntimeError):
            pass
        finally:
            subscribers.discard(q)
            receiver.cancel()

    return app


def _json_body(data: bytes) -> Any:
    """A JSON body, or BadRequest before anything changes: not UTF-8, not JSON, nested past
    the parser's recursion limit (``[[[...`` 20,000 deep), an integer of more digits than
    Python converts (``sys.set_int_max_str_digits``), or text no answer could carry (a lone
    surrogate such as ``"\\ud800"``: it would be learned, then fail on the way out)."""
    try:
        payload = json.loads(data)
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise BadRequest(f"the body is not JSON ({exc})") from None
    except RecursionError:
        raise BadRequest("the JSON body is nested too deeply") from None
    except ValueError as exc:  # int digits over the interpreter's limit
        raise BadRequest(f"the JSON body holds an unusable number ({exc})") from None
    values = list(payload.items()) if isinstance(payload, dict) else [("body", payload)]
    for key, value in values:
        if isinstance(value, str):
            check_text(value, f"the JSON body's {key!r}")
    return payload


async def _drain(ws: WebSocket) -> None:
    """Read (and ignore) what the client sends, until it goes away."""
    with contextlib.suppress(WebSocketDisconnect, RuntimeError):
        while True:
            message = await ws.receive()
            if message.get("type") == "websocket.disconnect":
                return


def open_socket(host: str, port: int) -> socket.socket:
    """A listening TCP socket (port 0: a free one), so the caller knows the port at once.

    Made with ``IPPROTO_TCP`` explicitly: asyncio sets TCP_NODELAY on accepted connections only
    then, and without it a keep-alive response (headers, then body) waits ~40 ms for the
    client's delayed ACK."""
    family = socket.AF_INET6 if ":" in host.strip("[]") else socket.AF_INET
    sock = socket.socket(family, socket.SOCK_STREAM, socket.IPPROTO_TCP)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    try:
        sock.bind((host.strip("[]"), port))
    except OSError:
        sock.close()
        raise
    sock.listen(128)
    sock.set_inheritable(True)
    return sock


def serve(
    service: SharedAgent,
    sock: socket.socket,
    token: str | None = None,
    on_ready: Callable[[str | None], None] | None = None,
    wyoming: str | None = None,
) -> None:
    """Run uvicorn on ``sock`` until SIGINT/SIGTERM (the agent closes on the way out);
    ``on_ready`` gets the Wyoming URI (None without ``wyoming``)."""
    import uvicorn

    app = create_app(service, token, wyoming, hosts=allowed_hosts(sock.getsockname()[0]))
    server = uvicorn.Server(server_config(app))
    if on_ready is not None:
        original = server.startup

        async def startup(sockets: Any = None) -> None:
            await original(sockets=sockets)
            if server.started:
                on_ready(getattr(app.state, "wyoming", None))

        server.startup = startup  # type: ignore[method-assign]
    server.run(sockets=[sock])


def server_config(app: ASGIApp) -> Any:
    """uvicorn's config for the service: h11 (its receive buffer caps headers at
    :data:`MAX_HEADERS` while they arrive; httptools has no such cap), with a
    :data:`HEADER_TIMEOUT` for the request line and headers and :data:`KEEP_ALIVE` for idle
    connections, so slow-header clients cannot hold sockets (docs/embedding.md: threat model)."""
    import uvicorn

    from teachbot.agent.service.headers import HeaderTimeoutProtocol

    return uvicorn.Config(
        app,
        log_level="warning",
        lifespan="on",
        ws="auto",
        access_log=False,
        http=HeaderTimeoutProtocol,
        h11_max_incomplete_event_size=MAX_HEADERS,
        timeout_keep_alive=int(KEEP_ALIVE),
    )
