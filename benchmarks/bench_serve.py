"""Latency, throughput and memory of `asa serve`, against a server it starts on 127.0.0.1.

Run: .venv/bin/python benchmarks/bench_serve.py [--requests 200] [--clients 50]
     [--utterances 20] [--workers 2] [--leak-utterances 10000] [--leak-check 1000]
     [--compare OTHER_PYTHON]

The server is the command a user types (``python -m asa serve``), in its own process, with
its worker processes. Three measurements, each printed:

1. Latency on a warm server (one WebSocket client, one 20-word sentence at a time): from
   sending the text to receiving the sentence's JSON message, and to receiving its audio;
   median and p99 over ``--requests`` sends, against the median times ``synthesize()`` and
   ``speak()`` of the same sentence take in this process, measured just before each send.
   The issue's expectation is against synthesis: median at most 1.3x and p99 at most 2x
   that time; the ratio to ``speak()`` shows what the server itself adds. Times are
   stamped when a message arrives, before the client parses it. The p99 of the in-process
   synthesis over its median is printed too: the machine's own noise, which a server's
   p99 ratio cannot be expected to beat. ``--compare PYTHON`` starts a second server with
   that interpreter (another checkout's) for this part, and alternates the sends between
   the two, each against its own in-process timings: two runs one after the other on a
   shared machine may see different loads, alternated sends see the same.
2. ``--clients`` concurrent WebSocket clients x ``--utterances`` utterances each, with
   ``--workers`` workers: sentences per second, p50/p99 latency (send -> audio received),
   errors.
3. Leak check: the same clients go on until ``--leak-utterances`` utterances have been
   served; the server process's resident memory (VmRSS, and its peak VmHWM) after
   ``--leak-check`` utterances and at the end (expected within 10%), and the workers' RSS.

The clients run in this process (asyncio); on a 2-core machine they compete with the
server for the cores, so the figures are a floor of what the server does on its own.
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import socket
import statistics
import subprocess
import sys
import tempfile
import time
import urllib.request
from pathlib import Path

import numpy as np

SENTENCE = (
    "The city council said on Tuesday that the old bridge across the river "
    "would finally close for repairs next spring."
)  # 20 words


def _free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


def _memory(pid: int) -> dict[str, int]:
    fields = {}
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        name, _, value = line.partition(":")
        if name in ("VmRSS", "VmHWM"):
            fields[name] = int(value.split()[0])  # kB
    return fields


def _children(pid: int) -> list[int]:
    found = []
    for task in Path(f"/proc/{pid}/task").iterdir():
        found += [int(p) for p in (task / "children").read_text().split()]
    return found


def _percentile(values: list[float], q: float) -> float:
    return float(np.percentile(np.asarray(values), q))


def _ms(seconds: float) -> str:
    return f"{seconds * 1000:.1f} ms"


async def _utterance(ws, text: str) -> tuple[float, float, int, int]:
    """Send one text; return (to first JSON, to its audio, sentences, errors)."""
    sent = time.perf_counter()
    first_json = first_audio = None
    sentences = errors = 0
    while True:
        message = await ws.recv()
        # Stamped on arrival: the client's own parsing of the message is not the server's.
        arrived = time.perf_counter() - sent
        if isinstance(message, bytes):
            if first_audio is None:
                first_audio = arrived
            continue
        data = json.loads(message)
        if data["type"] == "sentence":
            sentences += 1
            if first_json is None:
                first_json = arrived
        elif data["type"] == "error":
            errors += 1
            return first_json or 0.0, first_audio or 0.0, sentences, errors
        elif data["type"] == "done":
            return first_json, first_audio, sentences, errors


async def _latency(urls: dict[str, str], requests: int) -> dict[str, dict[str, list[float]]]:
    """Server latencies, each send right after one in-process speak() and synthesize() of
    the same sentence, so that both see the same load of a shared machine. With several
    servers, their sends alternate (in turn first), so that all see the same minutes."""
    from websockets.asyncio.client import connect

    from asa.pipeline import speak
    from asa.speech import synthesize

    times = {name: {"json": [], "audio": [], "speak": [], "synthesis": []} for name in urls}
    speak(SENTENCE, backend="espeak")
    sockets = {name: await connect(url, max_size=2**24) for name, url in urls.items()}
    try:
        for ws in sockets.values():
            await ws.recv()  # ready
        names = list(urls)
        for i in range(requests + 10):
            for name in names if i % 2 == 0 else names[::-1]:
                started = time.perf_counter()
                speak(SENTENCE, backend="espeak", seed=i)
                speak_time = time.perf_counter() - started
                started = time.perf_counter()
                synthesize(SENTENCE, backend="espeak")
                synthesis_time = time.perf_counter() - started
                ws = sockets[name]
                await ws.send(json.dumps({"type": "speak", "text": SENTENCE}))
                first_json, first_audio, _, errors = await _utterance(ws, SENTENCE)
                if errors:
                    raise SystemExit("the server answered an error during the latency run")
                await asyncio.sleep(0.01)  # the worker is idle again before the next send
                if i >= 10:  # the first ten warm the connection up
                    values = (first_json, first_audio, speak_time, synthesis_time)
                    for kind, value in zip(times[name], values, strict=True):
                        times[name][kind].append(value)
    finally:
        for ws in sockets.values():
            await ws.close()
    return times


def _print_latency(name: str, times: dict[str, list[float]]) -> None:
    speak_time = statistics.median(times["speak"])
    synth_time = statistics.median(times["synthesis"])
    print(
        f"   {name}speak() in this process: median {_ms(speak_time)}, p99 "
        f"{_ms(_percentile(times['speak'], 99))} (synthesis alone: median {_ms(synth_time)})"
    )
    for kind, values in (("first JSON", times["json"]), ("its audio", times["audio"])):
        median, p99 = statistics.median(values), _percentile(values, 99)
        print(
            f"   {name}to {kind:10s}: median {_ms(median)} = {median / speak_time:.2f}x speak, "
            f"p99 {_ms(p99)} = {p99 / speak_time:.2f}x speak "
            f"({median / synth_time:.2f}x / {p99 / synth_time:.2f}x synthesis)"
        )
    synth_p99 = _percentile(times["synthesis"], 99)
    print(
        f"   {name}synthesis alone in this process: p99 {_ms(synth_p99)} = "
        f"{synth_p99 / synth_time:.2f}x its median (the machine's own noise: a p99 of the "
        "server below that ratio cannot be asked for)"
    )


async def _clients(url: str, clients: int, each: int, on_progress=None) -> dict:
    from websockets.asyncio.client import connect

    latencies: list[float] = []
    totals = {"sentences": 0, "errors": 0, "utterances": 0}

    async def one() -> None:
        async with connect(url, max_size=2**24, open_timeout=60) as ws:
            await ws.recv()
            for _ in range(each):
                await ws.send(json.dumps({"type": "speak", "text": SENTENCE}))
                _, first_audio, sentences, errors = await _utterance(ws, SENTENCE)
                latencies.append(first_audio)
                totals["sentences"] += sentences
                totals["errors"] += errors
                totals["utterances"] += 1
                if on_progress is not None:
                    on_progress(totals["utterances"])

    started = time.perf_counter()
    await asyncio.gather(*(one() for _ in range(clients)))
    totals["seconds"] = time.perf_counter() - started
    totals["latencies"] = latencies
    return totals


def _serve(python: str, port: int, workers: int, queue: int) -> subprocess.Popen:
    # In a neutral folder: `python -m asa` imports the asa that interpreter has installed.
    return subprocess.Popen(
        [python, "-m", "asa", "serve", "--port", str(port), "--backend", "espeak",
         "--workers", str(workers), "--queue", str(queue), "--log-level", "warning"],
        cwd=tempfile.gettempdir(),
    )  # fmt: skip


def _wait_for(server: subprocess.Popen, port: int) -> None:
    deadline = time.monotonic() + 120
    while True:
        try:
            urllib.request.urlopen(f"http://127.0.0.1:{port}/health", timeout=5).close()
            return
        except OSError:
            if server.poll() is not None or time.monotonic() > deadline:
                raise SystemExit("asa serve did not start") from None
            time.sleep(0.2)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--requests", type=int, default=200, help="latency sends (default 200)")
    parser.add_argument("--clients", type=int, default=50)
    parser.add_argument("--utterances", type=int, default=20, help="per client (default 20)")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--leak-utterances", type=int, default=10_000, help="0 skips the check")
    parser.add_argument("--leak-check", type=int, default=1_000)
    parser.add_argument(
        "--compare",
        metavar="PYTHON",
        help="another checkout's interpreter: its server's latency is measured too, its sends "
        "alternated with this one's (e.g. /work/main/.venv/bin/python)",
    )
    options = parser.parse_args()
    assert len(SENTENCE.split()) == 20

    print(f"load average before: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    port = _free_port()
    queue = max(64, 2 * options.clients)
    server = _serve(sys.executable, port, options.workers, queue)
    other = other_url = None
    if options.compare:
        other_port = _free_port()
        other = _serve(options.compare, other_port, options.workers, queue)
        other_url = f"ws://127.0.0.1:{other_port}/stream"
    try:
        _wait_for(server, port)
        if other is not None:
            _wait_for(other, other_port)
        url = f"ws://127.0.0.1:{port}/stream"

        urls = {"": url}
        if other is not None:
            urls = {"this:  ": url, "other: ": other_url}
        latencies = asyncio.run(_latency(urls, options.requests))
        print(
            f"\n1. latency, one client, a 20-word sentence, {options.requests} sends (warm server)"
            + (f"; sends alternated with --compare {options.compare}" if other else "")
        )
        for name, times in latencies.items():
            _print_latency(name, times)
        print("   expected (issue 20): median <= 1.3x, p99 <= 2x synthesis")
        if other is not None:  # the rest measures this checkout's server alone
            other.terminate()
            other.wait(timeout=30)

        result = asyncio.run(_clients(url, options.clients, options.utterances))
        lat = result["latencies"]
        print(
            f"\n2. {options.clients} clients x {options.utterances} utterances, "
            f"{options.workers} workers: {result['sentences']} sentences in "
            f"{result['seconds']:.1f} s = {result['sentences'] / result['seconds']:.1f} "
            f"sentences/s; latency p50 {_ms(_percentile(lat, 50))}, "
            f"p99 {_ms(_percentile(lat, 99))}; "
            f"errors {result['errors']}"
        )

        if options.leak_utterances:
            done = options.clients * options.utterances + options.requests + 10
            marks: dict[str, dict] = {}

            def progress(count: int) -> None:
                if "check" not in marks and done + count >= options.leak_check:
                    marks["check"] = _memory(server.pid)

            remaining = max(0, options.leak_utterances - done)
            each = max(1, -(-remaining // options.clients))  # rounded up: at least the total
            if done >= options.leak_check:
                marks["check"] = _memory(server.pid)
            result = asyncio.run(_clients(url, options.clients, each, progress))
            total = done + result["utterances"]
            end = _memory(server.pid)
            check = marks["check"]
            workers = [_memory(pid).get("VmRSS", 0) for pid in _children(server.pid)]
            print(
                f"\n3. memory of the server process after {options.leak_check} and {total} "
                f"utterances: RSS {check['VmRSS'] / 1024:.1f} -> {end['VmRSS'] / 1024:.1f} MiB "
                f"({end['VmRSS'] / check['VmRSS'] - 1:+.1%}), peak {check['VmHWM'] / 1024:.1f} "
                f"-> {end['VmHWM'] / 1024:.1f} MiB ({end['VmHWM'] / check['VmHWM'] - 1:+.1%}); "
                f"errors {result['errors']}; child processes' RSS "
                + ", ".join(f"{kb / 1024:.0f}" for kb in workers)
                + " MiB (expected: within 10%)"
            )
    finally:
        for process in (server, other):
            if process is not None:
                process.terminate()
                process.wait(timeout=30)
    print(f"load average after: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")


if __name__ == "__main__":
    main()
