"""``teachbot serve`` and ``teachbot wyoming``: the agent as a local service."""

from __future__ import annotations

import argparse
import logging
import os
import sys
from typing import Any

from teachbot.agent.cli.common import UsageError, memory_path, print_json, shown
from teachbot.agent.config import TeachbotConfig
from teachbot.agent.service.perceive import PERCEIVER_NICE

log = logging.getLogger(__name__)

#: The shortest bearer token ``serve`` takes.
MIN_TOKEN = 16


def _cmd_serve(args: argparse.Namespace, config: TeachbotConfig) -> int:
    from teachbot.agent.service.http import is_loopback, open_socket, serve
    from teachbot.agent.service.shared import SharedAgent

    token = args.token if args.token is not None else os.environ.get("TEACHBOT_TOKEN") or None
    if token is not None and not token.strip():
        raise UsageError("--token must not be empty")
    if token is not None and len(token.strip()) < MIN_TOKEN:
        raise UsageError(
            f"--token is {len(token.strip())} characters: give at least {MIN_TOKEN} (anyone on "
            "the network may guess a short one), e.g. python -c 'import secrets; "
            "print(secrets.token_urlsafe())'"
        )
    if not is_loopback(args.host) and token is None:
        raise UsageError(
            f"--host {args.host} is not loopback: anyone on that network could teach the robot;"
            " give --token TOKEN (clients send Authorization: Bearer TOKEN)"
        )
    if not 0 <= args.port <= 65535:
        raise UsageError(f"--port must be 0..65535, got {args.port}")
    if args.perceivers < 1:
        raise UsageError(f"--perceivers must be at least 1, got {args.perceivers}")
    if not 0 <= args.perceiver_nice <= 19:
        raise UsageError(f"--perceiver-nice must be 0..19, got {args.perceiver_nice}")
    if args.wyoming is not None:
        _check_wyoming_uri(args.wyoming, stdio=False, opt_in=args.wyoming_unauthenticated)
    path = memory_path(args, config)
    sock = open_socket(args.host, args.port)
    host, port = sock.getsockname()[:2]
    host = _reachable(host)
    address = f"[{host}]" if ":" in host else host
    service = SharedAgent(
        config, path, perceivers=args.perceivers, perceiver_nice=args.perceiver_nice
    )
    try:
        service.setup()  # a memory that cannot be opened fails here: exit 2, nothing served
        if args.preload:  # the models load before "ready": the first request is not slow
            service.preload(_warm_frame(args.warm_frame))
    except BaseException:
        sock.close()
        service.close()
        raise

    def ready(wyoming: str | None) -> None:
        started = {"url": f"http://{address}:{port}", "memory": shown(path)}
        if wyoming is not None:
            started["wyoming"] = wyoming
        print_json(started)
        sys.stdout.flush()

    serve(service, sock, token, on_ready=ready, wyoming=args.wyoming)
    return 0


def _warm_frame(path: str | None) -> Any:
    """``--warm-frame``: the image, or a usage error naming what is wrong with it."""
    if path is None:
        return None
    from teachbot.perception.vision.images import ImageError, load_image

    try:
        return load_image(path)
    except (ImageError, OSError) as exc:
        raise UsageError(f"--warm-frame {path}: {exc}") from None


def _reachable(host: str) -> str:
    """An address clients can use: a wildcard bind (0.0.0.0, ::) is shown as this machine's
    address on its default route (the one another robot reaches it on), else its name."""
    import socket

    if host not in ("0.0.0.0", "::"):
        return host
    family = socket.AF_INET6 if host == "::" else socket.AF_INET
    probe = "2001:db8::1" if host == "::" else "192.0.2.1"  # documentation addresses: no packet
    try:
        with socket.socket(family, socket.SOCK_DGRAM) as s:
            s.connect((probe, 9))
            return str(s.getsockname()[0])
    except OSError:
        return socket.gethostname()


def _check_wyoming_uri(uri: str, stdio: bool, opt_in: bool) -> Any:
    """The parsed Wyoming URI, or a usage error naming the forms allowed. The Wyoming protocol
    has no authentication: off loopback anyone on the network could teach and make the robot
    forget, so that needs ``--wyoming-unauthenticated`` (and is then logged as a warning)."""
    from urllib.parse import urlparse

    from teachbot.agent.service.http import is_loopback

    try:
        parsed = urlparse(uri)
    except ValueError as exc:  # urllib: "Invalid IPv6 URL"
        raise UsageError(f"Wyoming URI {uri}: {exc}") from None
    schemes = ("tcp", "unix", "stdio") if stdio else ("tcp", "unix")
    if parsed.scheme not in schemes:
        forms = "tcp://HOST:PORT, unix://PATH" + (" or stdio://" if stdio else "")
        raise UsageError(f"Wyoming URI must be {forms}, got {uri}")
    if parsed.scheme != "tcp":
        return parsed
    try:
        port = parsed.port
    except ValueError:  # urllib: "Port out of range 0-65535" or not a number
        raise UsageError(f"Wyoming URI {uri}: the port must be 0..65535") from None
    if parsed.hostname is None or port is None:
        raise UsageError(f"Wyoming URI {uri}: give tcp://HOST:PORT")
    if not is_loopback(parsed.hostname):
        if not opt_in:
            raise UsageError(
                f"Wyoming URI {uri} is not loopback and the Wyoming protocol has no "
                "authentication: anyone on that network could teach the robot or make it "
                "forget; give --wyoming-unauthenticated to serve it anyway (on a trusted network)"
            )
        log.warning(
            "Wyoming on %s: no authentication; anyone who can reach it can teach the robot "
            "and make it forget",
            uri,
        )
    return parsed


def _cmd_wyoming(args: argparse.Namespace, config: TeachbotConfig) -> int:
    import asyncio

    from teachbot.agent.service.wyoming import run_wyoming

    parsed = _check_wyoming_uri(args.uri, stdio=True, opt_in=args.wyoming_unauthenticated)

    def ready(uri: str) -> None:
        if parsed.scheme != "stdio":
            print_json({"uri": uri, "memory": shown(path)})
            sys.stdout.flush()

    path = memory_path(args, config)
    asyncio.run(run_wyoming(args.uri, config, path, on_ready=ready))
    return 0


def register(sub: Any) -> None:
    """Add this family's sub-commands."""
    se = sub.add_parser(
        "serve", help="the agent as a local HTTP + WebSocket service, live view at /"
    )
    se.add_argument("--host", default="127.0.0.1", help="address to listen on (default loopback)")
    se.add_argument("--port", type=int, default=8765, help="TCP port (default 8765; 0: any free)")
    se.add_argument(
        "--token", help="bearer token clients must send (required off loopback; or TEACHBOT_TOKEN)"
    )
    se.add_argument("--memory", help="the memory file (default from the config)")
    se.add_argument(
        "--wyoming",
        metavar="URI",
        help="also serve the Wyoming protocol on URI (tcp://HOST:PORT) on the same agent: a "
        "voice pipeline speaks there while the robot's camera posts frames to HTTP",
    )
    se.add_argument(
        "--wyoming-unauthenticated",
        action="store_true",
        help="allow --wyoming off loopback: the Wyoming protocol has no authentication",
    )
    se.add_argument(
        "--perceivers", type=int, default=1, help="frames perceived at once (default 1)"
    )
    se.add_argument(
        "--perceiver-nice",
        type=int,
        default=PERCEIVER_NICE,
        help=f"CPU niceness added to the perception processes (default {PERCEIVER_NICE}: "
        "turns and answers go first when the cores are short; 0: frames compete equally)",
    )
    se.add_argument(
        "--preload",
        action=argparse.BooleanOptionalAction,
        default=True,
        help="load the perception models and the recogniser before printing the start line, "
        "so the first frame and WAV are as fast as the rest (default; --no-preload: on first use)",
    )
    se.add_argument(
        "--warm-frame",
        metavar="IMAGE",
        help="a camera frame with a person in it, perceived once at start (--preload): the "
        "landmark models' first run is then not on the first real frame",
    )
    se.add_argument("--config", default=argparse.SUPPRESS, help="YAML configuration file")
    se.set_defaults(handler=_cmd_serve)

    wy = sub.add_parser("wyoming", help="the agent as a Wyoming protocol service (voice pipelines)")
    wy.add_argument("--uri", default="tcp://127.0.0.1:10700", help="tcp://HOST:PORT (default)")
    wy.add_argument("--memory", help="the memory file (default from the config)")
    wy.add_argument(
        "--wyoming-unauthenticated",
        action="store_true",
        help="allow a --uri off loopback: the Wyoming protocol has no authentication",
    )
    wy.add_argument("--config", default=argparse.SUPPRESS, help="YAML configuration file")
    wy.set_defaults(handler=_cmd_wyoming)
