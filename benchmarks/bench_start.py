"""How fast a command is from the first call: start-up, writers, memory (issue 17).

Run: .venv/bin/python benchmarks/bench_start.py [--words 615] [--pairs 5] [--repeat 5]
[--in-process] (the last: the in-process parts 5 and 6 alone, the writers and the backends)

Every ratio is measured in this run, on this machine; peak RSS is each child process's own
(``os.wait4``), in MB. The asa and huge packages are byte-compiled first (as ``pip install``
of a wheel does), so that a run measures start-up and not the compiling of sources, which an
editable install under ``PYTHONDONTWRITEBYTECODE`` would otherwise repeat on every call.

1. Whole process, paired runs: ``asa speak -f <text> -o x.bml --wav x.wav`` against the
   ``espeak-ng`` program (``espeak-ng -f <text> -w x.wav``, Debian's ``espeak-ng`` package)
   on the same 615-word text (``bench_speak.build_text``); the median of the per-pair ratios
   (target <= 1.5). Skipped, with a message, where ``espeak-ng`` is not installed. After
   each pair a run without ``--wav`` gives what the WAV costs, as the median difference.
2. ``asa speak "Hello world." -o x.json``, median seconds (target <= 0.35 s).
3. ``asa --help``, median seconds (target <= 0.15 s).
4. ``asa speak -f <text> -o x.bml`` (espeak backend): peak RSS (target <= 120 MB).
5. In process: every writer on the spoken text against the synthesis of that text by the
   espeak backend: each writer's share (target <= 2%) and all of them together (target <=
   15%). A writer is timed as the commands run it (``asa.commands._outputs.render_output``
   into a ``RenderedOutput``, with the options the default settings give), best of
   ``--repeat``; beside it its first write right after the ``speak`` (every writer warmed on
   another script before, so that nothing of this text is cached but what ``speak`` left)
   and, for comparison with figures measured before, the best of ``--repeat`` into an
   ``io.BytesIO``, which no command writes into any more. The lip-sync cue tables (BML,
   Rhubarb) are made anew in every repeat, as in a command's one write; the phones the
   ``speak`` computed for the mouth are reused, as a command's writers reuse them.
6. In process: the ``estimate`` backend against the ``espeak`` backend on the same text,
   best of ``--repeat`` each (target <= 0.2).

The synthesis of 5 and 6 is the work of synthesis, timed in one process
(``ASA_ESPEAK_PROCESSES=1``): since a long text is spoken by two processes at once, the wall
time of a default synthesis is shorter, and a share of it would grow with the cores the
machine has rather than with the writer's cost. The shares against that wall time are
printed too.
"""

from __future__ import annotations

import argparse
import io
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "benchmarks"))

from bench_speak import build_text  # noqa: E402

TARGET_ESPEAK_RATIO = 1.5
TARGET_HELLO_S = 0.35
TARGET_HELP_S = 0.15
TARGET_RSS_MB = 120.0
TARGET_WRITER_SHARE = 0.02
TARGET_ALL_WRITERS_SHARE = 0.15
TARGET_ESTIMATE_RATIO = 0.2


def _compile_packages() -> None:
    import compileall

    for package in ("asa", "huge"):
        compileall.compile_dir(ROOT / package, quiet=1)


def _asa() -> list[str]:
    script = Path(sys.executable).parent / "asa"
    return [str(script)] if script.is_file() else [sys.executable, "-m", "asa"]


def _run(command: list[str], cwd: Path) -> tuple[float, float]:
    """Wall seconds and peak RSS (MB) of one child process; exits on its failure."""
    with tempfile.TemporaryFile() as errors:
        start = time.perf_counter()
        child = subprocess.Popen(command, cwd=cwd, stdout=subprocess.DEVNULL, stderr=errors)
        _, status, usage = os.wait4(child.pid, 0)
        seconds = time.perf_counter() - start
        child.returncode = os.waitstatus_to_exitcode(status)
        if child.returncode:
            errors.seek(0)
            message = errors.read().decode("utf-8", "replace").strip()
            raise SystemExit(f"{' '.join(command)} failed ({child.returncode}): {message}")
    return seconds, usage.ru_maxrss / 1024.0  # Linux reports kilobytes


def _verdict(ok: bool) -> str:
    return "ok" if ok else "ABOVE TARGET"


def _median_run(command: list[str], cwd: Path, runs: int) -> tuple[float, float]:
    results = [_run(command, cwd) for _ in range(runs)]
    return statistics.median(s for s, _ in results), max(m for _, m in results)


def bench_processes(text_file: Path, cwd: Path, pairs: int) -> None:
    asa = _asa()
    speak = [*asa, "speak", "-f", str(text_file), "-o", "x.bml", "--wav", "x.wav"]
    _run(speak, cwd)  # warm the file cache: every pair then starts alike
    espeak = shutil.which("espeak-ng")
    if espeak is None:
        print("espeak-ng program: not installed, ratio skipped (Debian: apt-get install espeak-ng)")
        seconds, rss = _median_run(speak, cwd, pairs)
        print(f"asa speak -f text -o x.bml --wav x.wav: {seconds:.3f} s, peak RSS {rss:.0f} MB")
    else:
        program = [espeak, "-f", str(text_file), "-w", "espeak.wav"]
        # The speak without --wav in the same minutes, for what the WAV costs: medians of
        # runs minutes apart (the RSS line below) differ by more than that on a shared machine.
        script_only = [*asa, "speak", "-f", str(text_file), "-o", "x.bml"]
        ratios, asa_runs, espeak_runs, wav_costs = [], [], [], []
        for _ in range(pairs):
            asa_run, espeak_run = _run(speak, cwd), _run(program, cwd)
            asa_runs.append(asa_run)
            espeak_runs.append(espeak_run)
            ratios.append(asa_run[0] / espeak_run[0])
            wav_costs.append(asa_run[0] - _run(script_only, cwd)[0])
        ratio = statistics.median(ratios)
        print(
            f"asa speak -f text -o x.bml --wav x.wav: median "
            f"{statistics.median(s for s, _ in asa_runs):.3f} s, "
            f"peak RSS {max(m for _, m in asa_runs):.0f} MB"
        )
        print(
            f"espeak-ng -f text -w x.wav:             median "
            f"{statistics.median(s for s, _ in espeak_runs):.3f} s, "
            f"peak RSS {max(m for _, m in espeak_runs):.0f} MB"
        )
        print(
            f"  ratio (median of {pairs} pairs): {ratio:.2f} "
            f"(target <= {TARGET_ESPEAK_RATIO}) {_verdict(ratio <= TARGET_ESPEAK_RATIO)}"
        )
        print(
            f"  --wav x.wav costs {statistics.median(wav_costs) * 1e3:.1f} ms (median of the "
            "same runs less a speak -f text -o x.bml run right after each pair)"
        )
    hello, hello_rss = _median_run([*asa, "speak", "Hello world.", "-o", "x.json"], cwd, pairs)
    print(
        f'asa speak "Hello world." -o x.json: median {hello:.3f} s, peak RSS {hello_rss:.0f} MB '
        f"(target <= {TARGET_HELLO_S} s) {_verdict(hello <= TARGET_HELLO_S)}"
    )
    helped, help_rss = _median_run([*asa, "--help"], cwd, pairs)
    print(
        f"asa --help: median {helped:.3f} s, peak RSS {help_rss:.0f} MB "
        f"(target <= {TARGET_HELP_S} s) {_verdict(helped <= TARGET_HELP_S)}"
    )
    bml, bml_rss = _median_run([*asa, "speak", "-f", str(text_file), "-o", "x.bml"], cwd, pairs)
    print(
        f"asa speak -f text -o x.bml: median {bml:.3f} s, peak RSS {bml_rss:.0f} MB "
        f"(target <= {TARGET_RSS_MB:.0f} MB) {_verdict(bml_rss <= TARGET_RSS_MB)}"
    )
    estimate = [*asa, "speak", "-f", str(text_file), "-o", "x.bml", "--backend", "estimate"]
    est, est_rss = _median_run(estimate, cwd, pairs)
    print(f"asa speak -f text -o x.bml --backend estimate: median {est:.3f} s, "
          f"peak RSS {est_rss:.0f} MB")  # fmt: skip


def _best(action, repeat: int) -> float:
    best = float("inf")
    for _ in range(repeat):
        start = time.perf_counter()
        action()
        best = min(best, time.perf_counter() - start)
    return best


def bench_in_process(text: str, repeat: int) -> None:
    from asa.commands._outputs import Output, render_output
    from asa.errors import AsaError
    from asa.formats import FORMATS
    from asa.lipsync import clear_caches
    from asa.pipeline import speak
    from asa.settings import Settings
    from asa.speech import synthesize

    try:
        wall = _best(lambda: synthesize(text, backend="espeak"), repeat)
        os.environ["ASA_ESPEAK_PROCESSES"] = "1"
        try:
            espeak = _best(lambda: synthesize(text, backend="espeak"), repeat)
        finally:
            del os.environ["ASA_ESPEAK_PROCESSES"]
    except AsaError as error:
        print(
            f"in process: espeak backend unavailable ({error}); writer and estimate ratios skipped"
        )
        return
    settings = Settings()
    outputs = [
        Output(f"x{fmt.extensions[0]}", name, settings.writer_options(name))
        for name, fmt in FORMATS.items()
    ]
    # Every writer's module imported and warmed on another script first: the first write
    # below is then a command's first write after its speak, with nothing of this text cached.
    warm = speak(text, backend="espeak", seed=1)
    for output in outputs:
        render_output(warm, output)
    script = speak(text, backend="espeak", seed=0)
    first = {
        output.format: _best(lambda o=output: render_output(script, o), 1) for output in outputs
    }
    print(
        f"in process: espeak synthesis of {len(script.speech.words)} words "
        f"({script.speech.duration:.1f} s of speech): {espeak * 1e3:.1f} ms in one process, "
        f"{wall * 1e3:.1f} ms wall time in two (best of {repeat}); shares are of the first"
    )
    print(
        "  each writer as the commands write (render_output into RenderedOutput): its first "
        f"write after the speak, best of {repeat}; into an io.BytesIO, best of {repeat}, "
        "for comparison with earlier figures"
    )
    total = total_first = total_bytesio = 0.0
    worst = ("", 0.0)
    print(
        f"  {'writer':<10} {'first ms':>9} {'best ms':>8} {'% of synthesis':>15} {'BytesIO ms':>11}"
    )

    def rendered(output) -> None:
        # As a command's one write: the cue tables a writer makes are not reused from the
        # repeat before (the phones, which speak's mouth made, are).
        clear_caches(keep_phones=True)
        render_output(script, output)

    def in_bytesio(output) -> None:
        clear_caches(keep_phones=True)
        FORMATS[output.format].writer(script, io.BytesIO(), **output.options)

    for output in outputs:
        seconds = _best(lambda o=output: rendered(o), repeat)
        into_bytesio = _best(lambda o=output: in_bytesio(o), repeat)
        total += seconds
        total_first += first[output.format]
        total_bytesio += into_bytesio
        share = seconds / espeak
        worst = max(worst, (output.format, share), key=lambda item: item[1])
        flag = "" if share <= TARGET_WRITER_SHARE else "  ABOVE TARGET"
        print(
            f"  {output.format:<10} {first[output.format] * 1e3:9.2f} {seconds * 1e3:8.2f} "
            f"{share * 100:14.1f}% {into_bytesio * 1e3:11.2f}{flag}"
        )
    share = total / espeak
    print(
        f"  all writers: {total * 1e3:.1f} ms = {share * 100:.1f}% of synthesis "
        f"(target <= {TARGET_ALL_WRITERS_SHARE * 100:.0f}%) "
        f"{_verdict(share <= TARGET_ALL_WRITERS_SHARE)}; largest single writer: {worst[0]} "
        f"{worst[1] * 100:.1f}% (target <= {TARGET_WRITER_SHARE * 100:.0f}% each)"
    )
    print(
        f"  first writes: {total_first * 1e3:.1f} ms = {total_first / espeak * 100:.1f}%; "
        f"into io.BytesIO: {total_bytesio * 1e3:.1f} ms = {total_bytesio / espeak * 100:.1f}%"
    )
    print(
        f"  against the two-process wall time: all writers {total / wall * 100:.1f}%, "
        f"{worst[0]} {worst[1] * espeak / wall * 100:.1f}%"
    )
    estimate = _best(lambda: synthesize(text, backend="estimate"), repeat)
    ratio = estimate / espeak
    print(
        f"in process: estimate backend {estimate * 1e3:.1f} ms vs espeak {espeak * 1e3:.1f} ms: "
        f"ratio {ratio:.3f} (target <= {TARGET_ESTIMATE_RATIO}) "
        f"{_verdict(ratio <= TARGET_ESTIMATE_RATIO)}; against the two-process wall time "
        f"{estimate / wall:.3f}"
    )


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--words", type=int, default=615)
    parser.add_argument("--pairs", type=int, default=5, help="whole-process runs of each")
    parser.add_argument("--repeat", type=int, default=5, help="in-process repeats (best of)")
    parser.add_argument(
        "--in-process", action="store_true", help="only the in-process part (5 and 6)"
    )
    args = parser.parse_args(argv)
    text = build_text(args.words)
    _compile_packages()
    with tempfile.TemporaryDirectory() as folder:
        cwd = Path(folder)
        text_file = cwd / "text.txt"
        text_file.write_text(text, encoding="utf-8")
        print(f"text: {len(text.split())} words; os.cpu_count() = {os.cpu_count()}")
        if not args.in_process:
            bench_processes(text_file, cwd, args.pairs)
    bench_in_process(text, args.repeat)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
