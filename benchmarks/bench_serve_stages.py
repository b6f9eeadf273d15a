"""Where the latency of `asa serve` goes: per-stage times of one sentence, at the median, the
99th percentile and over the slowest 2 % of sends (what makes the p99).

Run: .venv/bin/python benchmarks/bench_serve_stages.py [--requests 200] [--python PYTHON]

It starts ``PYTHON -m asa serve`` (this interpreter by default; another checkout's to
compare) with a few functions of the server wrapped to stamp ``time.perf_counter()`` (the
machine's monotonic clock, the same in every process): when the WebSocket frame reaches
the server, when the job is queued, when the worker starts it, calls for the speech, has
the speech and is done, when the event loop has the result, and when it has sent the
sentence. One client (in this process) sends the 20-word sentence of bench_serve.py as
bench_serve.py does, and stamps the arrival of the sentence's JSON and of its audio. The
wrapping costs some microseconds a stage; bench_serve.py gives the figures to quote.
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from bench_serve import SENTENCE, _free_port, _wait_for

_now = time.perf_counter
_SPEECH: dict[str, float] = {}


def stamped_sentence_job(*args):
    """sentence_job, with the times of its start, its speech and its end (in a worker)."""
    from asa.serve.workers import sentence_job
    from asa.speech import espeak

    if not _SPEECH:
        speech = espeak.Synthesis.speech

        def timed(self):
            _SPEECH["asked"] = _now()
            result = speech(self)
            _SPEECH["spoken"] = _now()
            return result

        espeak.Synthesis.speech = timed
    started = _now()
    result = sentence_job(*args)
    result["_worker"] = (started, _SPEECH["asked"], _SPEECH["spoken"], _now())
    return result


def serve(log_path: str, argv: list[str]) -> None:
    """Run ``asa serve`` with the stamps (the server process)."""
    import asa.serve.protocols as protocols
    import asa.serve.stream as stream
    import asa.serve.workers as workers
    from asa.cli import main

    log = open(log_path, "a", buffering=1)  # open for the life of the server
    first: dict[str, float] = {}
    submit = workers.WorkerPool.submit

    def stamped_submit(self, function, *args):
        if function is workers.sentence_job:
            function = stamped_sentence_job
        queued = _now()
        future = submit(self, function, *args)

        def done(future) -> None:
            if not future.cancelled() and future.exception() is None:
                future.result()["_pool"] = (queued, _now())

        future.add_done_callback(done)
        return future

    received = protocols._JsonWebSocketProtocol.data_received

    def stamped_received(self, data):
        first.setdefault("received", _now())
        return received(self, data)

    send_sentence = stream._Session._send_sentence

    async def stamped_send(self, message, result):
        looped = _now()
        await send_sentence(self, message, result)
        if "_worker" in result and "_pool" in result:
            stamps = {"received": first.pop("received", 0.0), "looped": looped, "written": _now()}
            worker, pool = result["_worker"], result["_pool"]
            stamps.update(zip(("started", "asked", "spoken", "ended"), worker, strict=True))
            stamps.update(zip(("queued", "resulted"), pool, strict=True))
            log.write(json.dumps(stamps) + "\n")

    workers.WorkerPool.submit = stamped_submit
    protocols._JsonWebSocketProtocol.data_received = stamped_received
    stream._Session._send_sentence = stamped_send
    sys.argv = ["asa", *argv]
    sys.exit(main())


STAGES = {
    "client -> server's socket": ("sent", "received"),
    "-> job queued (event loop)": ("received", "queued"),
    "-> worker starts": ("queued", "started"),
    "worker: before speech()": ("started", "asked"),
    "worker: speech()": ("asked", "spoken"),
    "worker: after speech": ("spoken", "ended"),
    "-> result in the loop": ("ended", "resulted"),
    "-> sentence and audio sent": ("resulted", "written"),
    "-> JSON at the client": ("resulted", "json"),
    "JSON -> audio at the client": ("json", "audio"),
    "TOTAL to JSON": ("sent", "json"),
}


async def _client(url: str, requests: int) -> tuple[list[dict], list[float]]:
    from websockets.asyncio.client import connect

    from asa.pipeline import speak
    from asa.speech import synthesize

    rows, synthesis = [], []
    async with connect(url, max_size=2**24) as ws:
        await ws.recv()
        for i in range(requests + 10):
            speak(SENTENCE, backend="espeak", seed=i)
            started = _now()
            synthesize(SENTENCE, backend="espeak")
            seconds = _now() - started
            sent = _now()
            await ws.send(json.dumps({"type": "speak", "text": SENTENCE}))
            row = {"sent": sent}
            while True:
                message = await ws.recv()
                arrived = _now()
                if isinstance(message, bytes):
                    row.setdefault("audio", arrived)
                    continue
                kind = json.loads(message)["type"]
                if kind == "sentence":
                    row.setdefault("json", arrived)
                elif kind in ("done", "error"):
                    break
            await asyncio.sleep(0.01)
            if i >= 10:
                rows.append(row)
                synthesis.append(seconds)
    return rows, synthesis


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--requests", type=int, default=200)
    parser.add_argument("--python", default=sys.executable, help="the server's interpreter")
    options = parser.parse_args()
    port = _free_port()
    log = Path(tempfile.mkdtemp()) / "stamps.jsonl"
    here = str(Path(__file__).resolve().parent)
    code = "import sys, bench_serve_stages as b; b.serve(sys.argv[1], sys.argv[2:])"
    argv = ["serve", "--port", str(port), "--backend", "espeak", "--log-level", "warning"]
    env = {**os.environ, "PYTHONPATH": here}
    print(f"load average before: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    # In a neutral folder: the interpreter imports the asa it has installed, not this one.
    server = subprocess.Popen(
        [options.python, "-c", code, str(log), *argv], env=env, cwd=tempfile.gettempdir()
    )
    try:
        _wait_for(server, port)
        rows, synthesis = asyncio.run(_client(f"ws://127.0.0.1:{port}/stream", options.requests))
    finally:
        server.terminate()
        server.wait(timeout=30)
    stamps = [json.loads(line) for line in log.read_text().splitlines()][-len(rows) :]
    for row, stamp in zip(rows, stamps, strict=True):
        row.update(stamp)
    total = np.array([row["json"] - row["sent"] for row in rows])
    slowest = np.argsort(total)[-max(2, len(rows) // 50) :]
    median_synthesis = statistics.median(synthesis)
    print(
        f"{len(rows)} sends; synthesis in this process: median {median_synthesis * 1e3:.2f} ms"
        f", p99 {np.percentile(synthesis, 99) * 1e3:.2f} ms"
    )
    print(f"{'stage (ms)':30s} {'median':>7s} {'p99':>7s} {'slowest 2%':>11s}")
    for name, (a, b) in STAGES.items():
        values = np.array([row[b] - row[a] for row in rows]) * 1e3
        print(
            f"{name:30s} {np.median(values):7.2f} {np.percentile(values, 99):7.2f} "
            f"{values[slowest].mean():11.2f}"
        )
    print(
        f"to JSON / synthesis: median {np.median(total) / median_synthesis:.2f}x, "
        f"p99 {np.percentile(total, 99) / median_synthesis:.2f}x"
    )
    print(f"load average after: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")


if __name__ == "__main__":
    main()
