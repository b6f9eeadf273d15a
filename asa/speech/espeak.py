"""The ``espeak`` backend: libespeak-ng through ctypes, with audio and phoneme timing.

By default it loads the library and data bundled in the PyPI package ``espeakng-loader``, so
``pip install`` alone gives speech. The environment variable ``ASA_ESPEAK_LIBRARY`` asks for
another library: ``system`` (the one the dynamic loader finds, with its own data) or a path
to a ``libespeak-ng`` file. Where the bundle is missing the system library is tried.

Timing comes from the synthesis callback: every PHONEME event carries the sample at which
the phoneme starts and the character position of its word in the text; a phoneme lasts
until the next one starts, and a word spans its phonemes (its onset is its first phoneme,
not its WORD event, which can come tens of milliseconds early). Words espeak says as one
("has been", "of the") are shared out by the phoneme counts of the words said alone
(``_share_merged``). Stress marks on the
phoneme mnemonics (``'oU`` primary, ``,a`` secondary) give the stress of vowels.

The library keeps global state, so one synthesis runs at a time per process (a lock).
Text is synthesized sentence by sentence with each sentence's time offset.

Same input, same samples, whatever was spoken before in the process: with the bundled data
every voice gets a variant without pitch flutter and roughness (both driven by counters
that run on from call to call, see ``_overlay_data``), and the noise generators (espeak's
own and the C library's rand()) are reseeded before each sentence. A library given without
its data folder (``system`` or a path) is asked where its data is, to get the same voices;
where it cannot say, only the reseeding applies.
"""

from __future__ import annotations

import atexit
import bisect
import ctypes
import functools
import marshal
import mmap
import os
import re
import shutil
import signal
import stat
import sys
import tempfile
import threading
import warnings
import zlib
from collections.abc import Sequence
from dataclasses import dataclass, replace
from pathlib import Path

from asa.errors import ParameterError, SpeechBackendError
from asa.lexical import SpokenWord
from asa.speech._common import chunk_spans, sentence_times, spoken_document, words_in
from asa.speech.types import Speech, TimedPhoneme, TimedWord
from huge.atomic import write_bytes
from huge.limits import check_duration, limit

__all__ = [
    "DEFAULT_PITCH",
    "DEFAULT_RATE",
    "DEFAULT_VOICE",
    "MAX_RATE",
    "MIN_RATE",
    "is_vowel",
    "list_voices",
    "speak_words",
    "synthesize",
]

DEFAULT_VOICE = "en-us"
DEFAULT_RATE = 175  # words per minute: espeak-ng's own default
DEFAULT_PITCH = 50  # espeak-ng's 0..100 scale, its own default
MIN_RATE, MAX_RATE = 80, 450  # the range espeak-ng accepts (speak_lib.h)

_AUDIO_OUTPUT_SYNCHRONOUS = 2
_INIT_PHONEME_EVENTS = 0x0001
_INIT_DONT_EXIT = 0x8000
_CHARS_UTF8 = 1
_ENDPAUSE = 0x1000
_POS_CHARACTER = 1
_PARAM_RATE = 1
_PARAM_PITCH = 3
_EVENT_PHONEME = 7
_EVENT_LIST_TERMINATED = 0
# espeak_TextToPhonemes: ASCII mnemonics with "|" between phonemes (bits 8-23 of the mode).
_PHONEME_SEPARATOR = ord("|") << 8
_PHONEME_COUNT_CACHE = 50_000
# Phoneme events that modify the phoneme before them rather than being one.
_MODIFIERS = frozenset({";"})
# espeak-ng cuts a data path longer than this, or silently uses the system data instead.
_MAX_DATA_PATH = 140
# Audio handed to the callback at a time: long buffers mean few Python calls.
_BUFFER_MS = 1000
_PR_SET_PDEATHSIG = 1  # prctl(2) option: a signal for the child when its parent ends
_FORK_WARNING = r"This process .* is multi-threaded, use of fork\(\) may lead to deadlocks"

# espeak's English vowel mnemonics start with one of these (consonants never do).
_VOWEL_START = frozenset("aeiouAEIOUV03@")
_STRESS_MARKS = {"'": 1, ",": 2}


def is_vowel(symbol: str) -> bool:
    """Whether an espeak phoneme mnemonic (stress marks removed) is a vowel."""
    return bool(symbol) and symbol[0] in _VOWEL_START


class _EventId(ctypes.Union):
    _fields_ = (
        ("number", ctypes.c_int),
        ("name", ctypes.c_char_p),
        ("string", ctypes.c_char * 8),
    )


class _Event(ctypes.Structure):
    _fields_ = (
        ("type", ctypes.c_int),
        ("unique_identifier", ctypes.c_uint),
        ("text_position", ctypes.c_int),
        ("length", ctypes.c_int),
        ("audio_position", ctypes.c_int),
        ("sample", ctypes.c_int),
        ("user_data", ctypes.c_void_p),
        ("id", _EventId),
    )


class _Voice(ctypes.Structure):
    _fields_ = (
        ("name", ctypes.c_char_p),
        ("languages", ctypes.c_void_p),
        ("identifier", ctypes.c_char_p),
        ("gender", ctypes.c_ubyte),
        ("age", ctypes.c_ubyte),
        ("variant", ctypes.c_ubyte),
        ("xx1", ctypes.c_ubyte),
        ("score", ctypes.c_int),
        ("spare", ctypes.c_void_p),
    )


_SynthCallback = ctypes.CFUNCTYPE(
    ctypes.c_int, ctypes.POINTER(ctypes.c_short), ctypes.c_int, ctypes.POINTER(_Event)
)

_LOCK = threading.RLock()
_ENGINE: _Engine | None = None


@dataclass(frozen=True)
class _VoiceInfo:
    language: str
    name: str
    identifier: str


def _is_english(voice: _VoiceInfo) -> bool:
    return voice.language.lower().split("-")[0] == "en"


_STEADY = "asa-steady"  # our variant name prefix: the voice with flutter and roughness off
# wavegen.c applies roughness only for values below its table size (8, N_ROUGHNESS); 8 is
# the one setting with no amplitude modulation at all (0 still modulates some vowels).
_STEADY_LINES = "flutter 0\nroughness 8\n"


def _overlay_data(data: str) -> tuple[str, bool]:
    """A short-path copy of espeak's data (symlinks) with steady variants of every voice.

    Two effects of espeak-ng's wavegen.c read counters that carry over from one synthesis
    to the next, so the same text gives different audio each time in a process: pitch
    "flutter" (``Flutter_ix``, which also moves the timing) and "roughness", which cuts the
    amplitude of every 2nd (3rd, 4th) glottal cycle counted by ``cycle_count``, a static
    that nothing resets, not even ``espeak_Terminate`` + ``espeak_Initialize``. The steady
    variants (``_STEADY_LINES``) turn both off, so every call depends on its input only.
    The overlay also keeps the data path under espeak's length limit. Returns the data
    folder and whether the steady variants exist (without symlinks: the bundled folder).

    The overlay is made once per user and data folder and kept in the temporary folder
    (:func:`_shared_overlay`), so a process neither builds nor removes a few hundred links
    and one killed before its exit leaves nothing behind; where that folder cannot be used,
    a private one is made and removed at exit.
    """
    shared = _shared_overlay(data)
    if shared is not None:
        return shared, True
    folder = tempfile.mkdtemp(prefix="asa-espeak-")
    atexit.register(shutil.rmtree, folder, True)
    root = os.path.join(folder, "espeak-ng-data")
    try:
        _build_overlay(data, root)
    except OSError:
        if len(data) > _MAX_DATA_PATH:
            raise SpeechBackendError(
                f"espeak: its data path {data!r} is over {_MAX_DATA_PATH} characters and no "
                f"short copy could be made in {folder}: set TMPDIR to a writable folder"
            ) from None
        return data, False
    if len(root) > _MAX_DATA_PATH:
        raise SpeechBackendError(
            f"espeak: no short path for its data ({root!r} is over {_MAX_DATA_PATH} "
            "characters): set TMPDIR to a shorter folder"
        )
    return root, True


#: Bumped when what an overlay holds changes, so that older overlays are not reused.
_OVERLAY_FORMAT = 2
_OVERLAY_DONE = ".asa-overlay-complete"


def _build_overlay(data: str, root: str) -> None:
    """Make the overlay of ``data`` at ``root`` (a folder that does not exist yet)."""
    voices = os.path.join(root, "voices")
    variants = os.path.join(voices, "!v")
    os.mkdir(root)
    _link_entries(data, root, but="voices")
    os.mkdir(voices)
    _link_entries(os.path.join(data, "voices"), voices, but="!v")
    os.mkdir(variants)
    _link_entries(os.path.join(data, "voices", "!v"), variants, files_only=True)
    # Atomically: another process may read a kept overlay's voice files at any time.
    write_bytes(
        Path(variants) / _STEADY,
        f"language variant\nname {_STEADY}\n{_STEADY_LINES}".encode(),
    )


def _overlay_description(data: str) -> bytes:
    # What the overlay's links depend on: the data folder and the names it holds (the links
    # follow the files, so new contents need no new overlay; new or removed names do).
    parts = [str(_OVERLAY_FORMAT), os.path.realpath(data), _STEADY, _STEADY_LINES]
    for folder in (data, os.path.join(data, "voices"), os.path.join(data, "voices", "!v")):
        with os.scandir(folder) as entries:
            parts.extend(sorted(entry.name for entry in entries))
        parts.append("/")
    return "\0".join(parts).encode("utf-8", "surrogateescape")


def _key_of(description: bytes) -> str:
    # A short name, not a proof: the overlay keeps its whole description, and one whose
    # description differs is not used (_shared_overlay). CRC-32 rather than a hash of
    # hashlib, whose OpenSSL would load before the speech of every `asa speak` starts.
    return f"{zlib.crc32(description):08x}{len(description):x}"


def _overlay_key(data: str) -> str:
    """The part of the name of ``data``'s kept overlay that depends on ``data``."""
    return _key_of(_overlay_description(data))


def _is_own_folder(path: str) -> bool:
    # A folder of this user's that nobody else may write to: a name in a shared temporary
    # folder can be taken by anyone, and its links decide what espeak reads.
    try:
        status = os.lstat(path)
    except OSError:
        return False
    return (
        stat.S_ISDIR(status.st_mode)
        and status.st_uid == os.getuid()
        and not status.st_mode & (stat.S_IWGRP | stat.S_IWOTH)
    )


def _shared_overlay(data: str) -> str | None:
    """The data folder of this user's kept overlay of ``data``, made if missing; None where
    it cannot be used (no POSIX user ids, an unreadable data folder, a folder name taken by
    someone else, a path over espeak's limit)."""
    if not hasattr(os, "getuid"):
        return None
    try:
        description = _overlay_description(data)
        key = _key_of(description)
        folder = os.path.join(tempfile.gettempdir(), f"asa-espeak-{os.getuid()}-{key}")
        root = os.path.join(folder, "espeak-ng-data")
        if len(root) > _MAX_DATA_PATH:
            return None
        if not os.path.lexists(folder):
            # Built aside, then renamed into place: a reader sees a whole overlay or none.
            building = tempfile.mkdtemp(prefix=f"asa-espeak-{os.getuid()}-{key}.", dir=None)
            try:
                _build_overlay(data, os.path.join(building, "espeak-ng-data"))
                Path(building, _OVERLAY_DONE).write_bytes(description)
                os.rename(building, folder)
            except OSError:
                shutil.rmtree(building, ignore_errors=True)  # another process was first
        # Complete, and of this description (not another one with the same short name).
        if _is_own_folder(folder) and Path(folder, _OVERLAY_DONE).read_bytes() == description:
            return root
    except OSError:
        pass
    return None


def _link_entries(source: str, folder: str, *, but: str = "", files_only: bool = False) -> None:
    """Symbolic links in ``folder`` to the entries of ``source`` (but the one named ``but``)."""
    with os.scandir(source) as entries:
        for entry in entries:
            if entry.name != but and (not files_only or entry.is_file()):
                os.symlink(entry.path, os.path.join(folder, entry.name))


def _find_system_library() -> str | None:
    import ctypes.util  # it imports subprocess: only for a library other than the bundled one

    return ctypes.util.find_library("espeak-ng")


def _bundled_on_linux() -> tuple[str, str] | None:
    """The library and data of the ``espeakng-loader`` wheel on Linux, found without
    importing it (its import loads :mod:`platform`, before the speech of `asa speak` can
    start); None elsewhere or where its folder is not laid out as its ``get_library_path``
    and ``get_data_path`` say (``libespeak-ng.so`` and ``espeak-ng-data`` beside it)."""
    import importlib.util

    if not sys.platform.startswith("linux"):
        return None
    spec = importlib.util.find_spec("espeakng_loader")
    if spec is None or not spec.submodule_search_locations:
        return None
    folder = Path(next(iter(spec.submodule_search_locations)))
    library, data = folder / "libespeak-ng.so", folder / "espeak-ng-data"
    if not (library.is_file() and data.is_dir()):
        return None
    return str(library), str(data)


def _locate() -> tuple[str, str | None, str]:
    """(library file, data folder or None for the library's own, description)."""
    wanted = os.environ.get("ASA_ESPEAK_LIBRARY", "").strip()
    if wanted and wanted != "bundled":
        if wanted == "system":
            found = _find_system_library()
            if found is None:
                raise SpeechBackendError(
                    "espeak: ASA_ESPEAK_LIBRARY=system but no system libespeak-ng was found: "
                    "install it (Debian: apt-get install libespeak-ng1) or unset the variable"
                )
            return found, None, f"system library {found}"
        if not Path(wanted).is_file():
            raise SpeechBackendError(
                f"espeak: ASA_ESPEAK_LIBRARY={wanted!r} is not a file: give the path to "
                "libespeak-ng, 'system' or 'bundled'"
            )
        return wanted, None, f"library {wanted}"
    bundled = _bundled_on_linux()
    if bundled is not None:
        return *bundled, f"bundled library {bundled[0]}"
    try:
        import espeakng_loader
    except ImportError:
        found = _find_system_library()
        if found is None:
            raise SpeechBackendError(
                "espeak: cannot load libespeak-ng: pip install espeakng-loader "
                "(or install the system library, Debian: apt-get install libespeak-ng1)"
            ) from None
        return found, None, f"system library {found}"
    library = espeakng_loader.get_library_path()
    return library, espeakng_loader.get_data_path(), f"bundled library {library}"


def _own_data(lib: ctypes.CDLL, options: int) -> str | None:
    """The data folder a library finds by itself (it is initialised once to ask), or None.

    Knowing it lets a system library get the steady voices too.
    """
    lib.espeak_Info.argtypes = (ctypes.POINTER(ctypes.c_char_p),)
    lib.espeak_Info.restype = ctypes.c_char_p
    lib.espeak_Terminate.restype = ctypes.c_int
    if lib.espeak_Initialize(_AUDIO_OUTPUT_SYNCHRONOUS, _BUFFER_MS, None, options) <= 0:
        return None
    found = ctypes.c_char_p()
    lib.espeak_Info(ctypes.byref(found))
    lib.espeak_Terminate()
    folder = found.value.decode("utf-8", "replace") if found.value else ""
    return folder if folder and (Path(folder) / "voices").is_dir() else None


class _Engine:
    """The loaded library, initialised once; every method must run under ``_LOCK``."""

    def __init__(self) -> None:
        library, data, self.description = _locate()
        try:
            lib = ctypes.CDLL(library)
        except OSError as error:
            raise SpeechBackendError(
                f"espeak: cannot load {library}: {error}; reinstall espeakng-loader "
                "(pip install --force-reinstall espeakng-loader)"
            ) from None
        lib.espeak_Initialize.argtypes = (ctypes.c_int, ctypes.c_int, ctypes.c_char_p, ctypes.c_int)
        lib.espeak_Initialize.restype = ctypes.c_int
        lib.espeak_SetSynthCallback.argtypes = (_SynthCallback,)
        lib.espeak_SetSynthCallback.restype = None
        lib.espeak_SetVoiceByName.argtypes = (ctypes.c_char_p,)
        lib.espeak_SetVoiceByName.restype = ctypes.c_int
        lib.espeak_SetParameter.argtypes = (ctypes.c_int, ctypes.c_int, ctypes.c_int)
        lib.espeak_SetParameter.restype = ctypes.c_int
        lib.espeak_ListVoices.argtypes = (ctypes.c_void_p,)
        lib.espeak_ListVoices.restype = ctypes.POINTER(ctypes.POINTER(_Voice))
        lib.espeak_Synth.argtypes = (
            ctypes.c_void_p,
            ctypes.c_size_t,
            ctypes.c_uint,
            ctypes.c_int,
            ctypes.c_uint,
            ctypes.c_uint,
            ctypes.c_void_p,
            ctypes.c_void_p,
        )
        lib.espeak_Synth.restype = ctypes.c_int
        lib.espeak_Synchronize.restype = ctypes.c_int
        # Phonemes of a word said alone, to share out words said together (_share_merged);
        # a library without it leaves such words untimed, as before.
        self._to_phonemes = getattr(lib, "espeak_TextToPhonemes", None)
        if self._to_phonemes is not None:
            self._to_phonemes.argtypes = (
                ctypes.POINTER(ctypes.c_char_p),
                ctypes.c_int,
                ctypes.c_int,
            )
            self._to_phonemes.restype = ctypes.c_char_p
        self._phoneme_counts: dict[tuple[str, str], int] = {}
        self.voice = ""  # the name given to espeak_SetVoiceByName by select()
        self._selected: tuple[str, int, int] | None = None  # what select() set last
        # Noise generators, reseeded before every synthesis (see synth). espeak-ng 1.52's
        # breath noise (f2, whisper... variants) uses its own generator, which
        # espeak_Initialize seeds from the clock; Klatt voices, and breath before 1.52, use
        # the C library's rand(), found through the library's handle so that it is the
        # srand its rand() shares. Either may be missing (older library, another platform).
        self._seeders = []
        for name, argtype in (("espeak_ng_SetRandSeed", ctypes.c_long), ("srand", ctypes.c_uint)):
            try:
                seeder = getattr(lib, name)
            except AttributeError:
                continue
            seeder.argtypes = (argtype,)
            seeder.restype = None
            self._seeders.append(seeder)
        options = _INIT_PHONEME_EVENTS | _INIT_DONT_EXIT
        if data is None:
            data = _own_data(lib, options)
        self.steady = False
        self.data = data
        self.data_folder = data
        if data is not None:
            data, self.steady = _overlay_data(data)
            self.data_folder = data
        path = data.encode() if data is not None else None
        rate = lib.espeak_Initialize(_AUDIO_OUTPUT_SYNCHRONOUS, _BUFFER_MS, path, options)
        if rate <= 0:
            raise SpeechBackendError(
                f"espeak: {self.description} failed to initialise (no data at {data!r}?): "
                "reinstall espeakng-loader"
            )
        self.lib = lib
        self.sample_rate = int(rate)
        self._samples = bytearray()  # the audio of the current synthesis, as it comes
        self._events: list[tuple[int, int, int, str]] = []
        self._stopped_by: BaseException | None = None  # what the callback caught
        # Kept on the instance: the library calls it for as long as the process lives.
        self._callback = _SynthCallback(self._on_synth)
        self.voices = self._list_voices()

    def _on_synth(self, wav, count, events) -> int:
        try:
            if wav and count > 0:
                # One copy, straight from the library's buffer.
                self._samples += (ctypes.c_char * (count * 2)).from_address(
                    ctypes.addressof(wav.contents)
                )
            i = 0
            while events[i].type != _EVENT_LIST_TERMINATED:
                event = events[i]
                if event.type == _EVENT_PHONEME:
                    symbol = event.id.string.decode("utf-8", "replace")
                    self._events.append((event.type, event.text_position, event.sample, symbol))
                i += 1
        except BaseException as error:
            # Ctrl+C lands here while espeak speaks; ctypes would print and drop it. Stop
            # the synthesis (a non-zero return) and raise it once espeak has returned.
            self._stopped_by = error
            return 1
        return 0

    def _list_voices(self) -> list[_VoiceInfo]:
        voices = self.lib.espeak_ListVoices(None)
        out = []
        i = 0
        while voices[i]:
            voice = voices[i].contents
            # languages: a priority byte, then a NUL-terminated language name.
            language = ctypes.string_at(voice.languages + 1).decode("utf-8", "replace")
            out.append(
                _VoiceInfo(
                    language=language,
                    name=(voice.name or b"").decode("utf-8", "replace"),
                    identifier=(voice.identifier or b"").decode("utf-8", "replace"),
                )
            )
            i += 1
        return out

    def variants(self) -> list[str]:
        """Names of the voice variants (``f3``, ``m2``...) in the data, where it can be found."""
        if self.data is None:
            return []
        folder = Path(self.data) / "voices" / "!v"
        try:
            return sorted(p.name for p in folder.iterdir() if p.is_file())
        except OSError:
            return []

    def _english(self) -> str:
        # asa reads English text: only English voices are offered (the whole list, about
        # 130 languages, is for asa timing --list-voices, not for one error line).
        return ", ".join(sorted({v.language for v in self.voices if _is_english(v)}))

    def select(self, *, voice: str, rate: int, pitch: int) -> None:
        base, _, variant = voice.partition("+")
        if self._selected == (voice, rate, pitch) and self.steady and not variant:
            # The library holds them still, and the steady plain voices carry nothing over
            # from one text to the next (see _may_fork): loading the voice again would
            # cost 0.1-0.2 ms a sentence. Other voices are loaded anew, which resets the
            # filter and echo state their variants keep.
            return
        self._selected = None
        key = base.lower()
        chosen = None
        for v in self.voices:
            if key in (v.language.lower(), v.identifier.lower(), v.name.lower()):
                chosen = v
                break
        # Listed only for a variant: a hundred files to look at on every sentence otherwise.
        variants = self.variants() if variant else []
        if chosen is None or (variant and variants and variant not in variants):
            raise ParameterError(
                f"espeak: unknown voice {voice!r}; English voices: {self._english()} "
                "(optionally with a variant, e.g. en-us+f3; asa timing --list-voices lists "
                "every voice)"
            )
        if not _is_english(chosen):
            raise ParameterError(
                f"espeak: voice {voice!r} speaks {chosen.language}, but asa speaks English "
                f"text; choose an English voice: {self._english()}"
            )
        name = chosen.identifier or base
        if self.steady and variant:
            # Made when first asked for: espeak lists at most 349 voices and variants.
            steady = Path(self.data_folder) / "voices" / "!v" / f"{_STEADY}-{variant}"
            if not steady.exists():
                body = (steady.parent / variant).read_text(encoding="utf-8", errors="replace")
                # Later lines of a voice file override earlier ones.
                write_bytes(steady, (body + "\n" + _STEADY_LINES).encode("utf-8"))
        if self.steady:
            name += f"+{_STEADY}-{variant}" if variant else f"+{_STEADY}"
        elif variant:
            name += f"+{variant}"
        if self.lib.espeak_SetVoiceByName(name.encode()) != 0:
            raise ParameterError(f"espeak: voice {voice!r} could not be selected")
        self.lib.espeak_SetParameter(_PARAM_RATE, rate, 0)
        self.lib.espeak_SetParameter(_PARAM_PITCH, pitch, 0)
        self.voice = name
        self._selected = (voice, rate, pitch)

    def phoneme_count(self, word: str) -> int:
        """How many phonemes the selected voice gives ``word`` spoken on its own."""
        if self._to_phonemes is None:
            return 0
        key = (self.voice, word)
        count = self._phoneme_counts.get(key)
        if count is None:
            if len(self._phoneme_counts) > _PHONEME_COUNT_CACHE:
                self._phoneme_counts.clear()
            pointer = ctypes.c_char_p(word.encode("utf-8") + b"\0")
            count = 0
            # One call per clause; the library moves the pointer on, to NULL at the end (a
            # word has fewer clauses than characters: the bound only guards the loop).
            for _ in range(len(word) + 1):
                if not pointer.value:
                    break
                out = self._to_phonemes(ctypes.byref(pointer), _CHARS_UTF8, _PHONEME_SEPARATOR)
                names = (out or b"").decode("utf-8", "replace").replace(" ", "|").split("|")
                count += sum(1 for name in names if name and name not in _MODIFIERS)
            self._phoneme_counts[key] = count
        return count

    def synth(self, text: str) -> tuple[bytearray, list[tuple[int, int, int, str]]]:
        """Audio samples (16-bit, the machine's byte order) and (type, 1-based char position,
        sample, symbol) phoneme events.

        The samples stay bytes: the helping copy of :class:`Synthesis` writes them out as they
        are, and never needs numpy (which the parent imports while the copy speaks).
        """
        self._samples = bytearray()
        self._events = []
        # Set every time: another user of the library (pyttsx3) may have replaced it.
        self.lib.espeak_SetSynthCallback(self._callback)
        data = text.encode("utf-8") + b"\0"
        flags = _CHARS_UTF8 | _ENDPAUSE
        # Per piece, so that a sentence's noise does not depend on what came before it.
        for seeder in self._seeders:
            seeder(0)
        self._stopped_by = None
        held = _hold_interrupts()
        try:
            status = self.lib.espeak_Synth(data, len(data), 0, _POS_CHARACTER, 0, flags, None, None)
        finally:
            _release_interrupts(held)
        if self._stopped_by is not None:
            error, self._stopped_by = self._stopped_by, None
            self._samples, self._events = bytearray(), []
            raise error
        if status != 0:
            raise SpeechBackendError(f"espeak: synthesis failed with status {status}")
        audio, events, self._samples, self._events = self._samples, self._events, bytearray(), []
        return audio, events


def _hold_interrupts() -> list | None:
    """Hold Ctrl+C back while espeak speaks; None where it is not ours to hold.

    Python raises KeyboardInterrupt as soon as it runs Python code, which during a
    synthesis is the callback: ctypes would print that as a traceback and carry on. Held,
    it is raised when the piece is spoken (:func:`_release_interrupts`).
    """
    if (
        threading.current_thread() is not threading.main_thread()
        or signal.getsignal(signal.SIGINT) is not signal.default_int_handler
    ):
        return None
    caught: list[int] = []
    signal.signal(signal.SIGINT, lambda number, frame: caught.append(number))
    return caught


def _release_interrupts(held: list | None) -> None:
    if held is None:
        return
    signal.signal(signal.SIGINT, signal.default_int_handler)
    if held:
        raise KeyboardInterrupt


def _engine() -> _Engine:
    global _ENGINE
    if _ENGINE is None:
        _ENGINE = _Engine()
    return _ENGINE


def list_voices() -> list[str]:
    """Language codes of the espeak voices (what ``voice=`` accepts), sorted.

    Returns
    -------
    list of str
        E.g. ``["af", ..., "en-us", ...]``. Voice names, identifiers and a ``+variant``
        suffix (``en-us+f3``) are accepted too.
    """
    with _LOCK:
        return sorted({v.language for v in _engine().voices})


def _check_number(name: str, value: object, low: int, high: int, default: int) -> int:
    if value is None:
        return default
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ParameterError(f"{name} must be a number, not {value!r}")
    if not low <= value <= high:
        raise ParameterError(f"{name} {value} is out of range: use {low}..{high}")
    return round(value)


@functools.lru_cache(maxsize=4096)  # espeak has a few hundred mnemonics; one call per event
def _split_stress(symbol: str) -> tuple[str, int | None]:
    stress = None
    while symbol and symbol[0] in "',%=":
        stress = _STRESS_MARKS.get(symbol[0], stress)
        symbol = symbol[1:]
    if is_vowel(symbol):
        return symbol, stress if stress is not None else 0
    return symbol, None


def _share_merged(
    owner: list[int | None],
    symbols: Sequence[str],
    begin: int,
    local: range,
    tokens: Sequence[SpokenWord],
    phoneme_count,
) -> None:
    """Give the words espeak spoke together with the word before them their own phonemes.

    espeak says some runs of words as one ("has been", "of the", "p.m.", "Nov. and"): it
    reports all their phonemes at the first word's position, which left the others without
    any (about 4% of the words of English prose). Here the first word's last phonemes go to
    the words after it that got none, as many to each as it has spoken on its own, provided
    the first word keeps at least its own count less one (otherwise the words were skipped,
    not merged, and are left without time). Modifiers (``;``, palatalised) go with the
    phoneme before them and are not counted. ``owner[begin:]`` are this piece's phonemes
    (``symbols``, their mnemonics, aligned with ``owner``), ``local`` its token indices;
    ``owner`` is changed in place.
    """
    owned: dict[int, list[int]] = {}
    for k in range(begin, len(owner)):
        token = owner[k]
        if token is not None:
            owned.setdefault(token, []).append(k)
    i = local.start
    while i < local.stop:
        ks = owned.get(i)
        j = i + 1
        while j < local.stop and j not in owned:
            j += 1
        if ks and j > i + 1:
            followers = range(i + 1, j)
            counts = [phoneme_count(tokens[f].text) for f in followers]
            real = sum(1 for k in ks if symbols[k] not in _MODIFIERS)
            keep = real - sum(counts)
            if all(counts) and keep >= max(1, phoneme_count(tokens[i].text) - 1):
                at = len(ks)
                for follower, count in zip(reversed(followers), reversed(counts), strict=True):
                    while count:
                        at -= 1
                        owner[ks[at]] = follower
                        count -= symbols[ks[at]] not in _MODIFIERS
        i = j


_SPACE = re.compile(r"\s")


class _WordAt:
    """Finds the word an espeak event's character position belongs to, in O(log n).

    espeak also reads symbols next to a word (``$5``, ``10%``): such a position goes to the
    nearest word in the same run of non-space characters (the earlier one of two equally
    near); a position in a run without a word (an emoji read out) goes to no word.

    Parameters
    ----------
    text : str
        The text the positions and spans refer to.
    words : sequence of SpokenWord
        The words of one synthesis piece, in text order.
    start, end : int
        The piece's span in ``text`` (every word and position lies inside it).
    """

    def __init__(self, text: str, words: Sequence[SpokenWord], start: int, end: int) -> None:
        self.starts = [w.start for w in words]
        self.ends = [w.end for w in words]
        self.spaces = [m.start() for m in _SPACE.finditer(text, start, end)]

    def _no_space(self, a: int, b: int) -> bool:
        return bisect.bisect_left(self.spaces, a) == bisect.bisect_left(self.spaces, b)

    def __call__(self, position: int) -> int | None:
        """Index (into the piece's words) of the word holding ``position``, or None."""
        before = bisect.bisect_right(self.starts, position) - 1
        if before >= 0 and position < self.ends[before]:
            return before
        best, distance = None, None
        if before >= 0 and self._no_space(self.ends[before], position):
            best, distance = before, position - self.ends[before] + 1
        after = before + 1
        if after < len(self.starts) and self._no_space(position, self.starts[after]):
            if distance is None or self.starts[after] - position < distance:
                best = after
        return best


def synthesize(
    text,
    *,
    voice: str | None = None,
    rate: float | None = None,
    pitch: float | None = None,
) -> Speech:
    """Speak a text with libespeak-ng: audio plus exact word and phoneme timing.

    Parameters
    ----------
    text : str or asa.lexical.Document or asa.lexical.analyze.Segmented
        The text to speak, or its analysis: its speakable text is spoken sentence by
        sentence and :attr:`Speech.words` align by index with ``document.spoken``.
    voice : str, optional
        An espeak voice (language code such as ``"en-us"``, name, or ``code+variant``);
        default ``"en-us"``.
    rate : float, optional
        Speaking rate in words per minute, 80..450; default 175.
    pitch : float, optional
        Base pitch on espeak's 0..100 scale; default 50.

    Returns
    -------
    Speech
        ``backend="espeak"``, 16-bit mono audio at the library's sample rate (22050 Hz),
        times in seconds.
    """
    with start(text, voice=voice, rate=rate, pitch=pitch) as synthesis:
        return synthesis.speech()


def start(
    text,
    *,
    voice: str | None = None,
    rate: float | None = None,
    pitch: float | None = None,
) -> Synthesis:
    """Start speaking a text; :meth:`Synthesis.speech` gives the same Speech as
    :func:`synthesize`.

    A long text with one of the plain voices is spoken by two processes from here on
    (see :class:`Synthesis`), so the caller can do other work, such as the rest of the text
    analysis, before it asks for the speech.

    Parameters
    ----------
    text, voice, rate, pitch
        As :func:`synthesize`.

    Returns
    -------
    Synthesis
        To be used as a context manager, which ends the synthesis however its block ends.

    Raises
    ------
    ParameterError, SpeechBackendError
        As :func:`synthesize`.
    """
    document = spoken_document(text)
    return Synthesis(
        document.speakable_text,
        document.spoken,
        chunk_spans(document),
        voice=voice,
        rate=rate,
        pitch=pitch,
        document=document,
    )


def speak_words(
    text: str,
    words: Sequence[SpokenWord],
    pieces: Sequence[tuple[int, int]],
    *,
    voice: str | None = None,
    rate: float | None = None,
    pitch: float | None = None,
) -> Speech:
    """Speak the ``pieces`` of ``text`` one after the other and time ``words`` in them.

    Parameters
    ----------
    text : str
        The speakable text the spans refer to.
    words : sequence of SpokenWord
        The words of the pieces, in text order; each gets one TimedWord (zero-length where
        espeak said nothing for it).
    pieces : sequence of (int, int)
        Character spans synthesized one call each, in order.
    voice, rate, pitch
        As :func:`synthesize`.

    Returns
    -------
    Speech
        Without sentences (the caller knows them).
    """
    with Synthesis(text, words, pieces, voice=voice, rate=rate, pitch=pitch) as synthesis:
        return synthesis.speech()


#: A text of at least this many characters, in two pieces or more, is spoken by two
#: processes; for a shorter one the fork costs more than it saves.
PARALLEL_MIN_CHARS = 600


class Synthesis:
    """The synthesis of the ``pieces`` of a text, under way; :meth:`speech` finishes it.

    Every piece is spoken from the same state of the library (see the module's notes), so
    pieces can be spoken in any order, by any process, and give the same samples and
    phoneme events. Where that is known to hold (the steady variant of a plain voice, the
    bundled data), a text long enough (:data:`PARALLEL_MIN_CHARS`) is spoken by two
    processes on Linux: a copy of this one (``os.fork``, made as the synthesis starts)
    takes pieces from the last one backwards while this process, once :meth:`speech` is
    called, takes them from the first one on; they meet in the middle. The result is
    byte-identical to speaking every piece here in order. Not with
    ``ASA_ESPEAK_PROCESSES=1`` in the environment, nor inside a process that runs other
    Python threads or was started by :mod:`multiprocessing` (the ``asa serve`` and
    ``asa batch`` workers): there, and for other voices, the pieces are spoken here in
    order. Whatever the copy fails to deliver (it crashed, it was stopped) is spoken here.

    Until the speech is put together, in :meth:`speech`, samples are bytes: neither process
    needs numpy to speak, so a caller may fork the copy before numpy is imported and import
    it (with the rest of its work) while the copy speaks, as ``asa speak`` does.

    Holds the library's lock from its start to :meth:`close` (the end of the ``with``
    block), which stops and reaps the copy however the block ends.
    """

    def __init__(
        self,
        text: str,
        words: Sequence[SpokenWord],
        pieces: Sequence[tuple[int, int]],
        *,
        voice: str | None = None,
        rate: float | None = None,
        pitch: float | None = None,
        document=None,
    ) -> None:
        voice = DEFAULT_VOICE if voice is None else voice
        if not isinstance(voice, str) or not voice.strip():
            raise ParameterError(f"voice must be a voice name, not {voice!r}")
        rate_wpm = _check_number("rate", rate, MIN_RATE, MAX_RATE, DEFAULT_RATE)
        pitch_value = _check_number("pitch", pitch, 0, 100, DEFAULT_PITCH)
        self._text = text
        self._words = words
        self._pieces = list(pieces)
        self._locals = words_in(words, self._pieces)
        self._document = document  # whose sentences the speech times, if given
        self._helper: _Helper | None = None
        self._locked = _LOCK.acquire()
        try:
            self._engine = _engine()
            self._engine.select(voice=voice.strip(), rate=rate_wpm, pitch=pitch_value)
            if _may_fork(self._engine, voice, self._pieces):
                try:
                    self._helper = _Helper(self)
                except OSError:
                    pass  # no fork: the pieces are spoken here
        except BaseException:
            self.close()
            raise

    def __enter__(self) -> Synthesis:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def close(self) -> None:
        """Stop and reap the helping process (if any) and release the library."""
        helper, self._helper = self._helper, None
        try:
            if helper is not None:
                helper.stop()
        finally:
            if self._locked:
                self._locked = False
                _LOCK.release()

    def speech(self) -> Speech:
        """The Speech of the text: finish the synthesis (at most once).

        Raises
        ------
        ParameterError
            When the speech passes the duration limit (as soon as it does, in text order).
        SpeechBackendError
            When the library fails on a piece.
        """
        if not self._locked:
            raise RuntimeError("the synthesis is closed")  # a bug of the caller
        try:
            return self._finish()
        finally:
            self.close()

    def _finish(self) -> Speech:
        n = len(self._pieces)
        sr = self._engine.sample_rate
        # Each piece's samples in text order: bytes spoken here, or a span of the helper's file.
        chunks: list[bytearray | _Span] = []
        phonemes: list[TimedPhoneme] = []
        owner: list[int | None] = []  # word index of each phoneme (None for pauses)
        offset = 0  # samples before the next piece

        def take(piece: _Piece) -> None:
            # The next piece in text order joins the speech.
            nonlocal offset
            audio, rows, owners = piece
            for (symbol, begin, finish, stress), word in zip(rows, owners, strict=True):
                start, end = (offset + begin) / sr, (offset + finish) / sr
                phonemes.append(TimedPhoneme(symbol, start, end, word, stress))
            owner.extend(owners)
            chunks.append(audio)
            offset += len(audio) // _SAMPLE_BYTES
            # Stop as soon as the speech passes the duration limit, before its audio grows
            # further (a text can outrun the word-count estimate made before synthesis).
            check_duration(offset / sr, what="the espeak speech")

        helper = self._helper
        received: dict[int, _Piece] = {}
        if helper is not None:
            # From the first piece on, until the next one is the helper's; each joins the
            # speech as it is spoken, while the helper speaks its last ones.
            claims = helper.claims
            while True:
                i = claims[0]
                if i >= claims[1]:
                    break
                claims[0] = i + 1
                take(self._piece(i))
            received = helper.results()
        for i in range(len(chunks), n):
            piece = received.pop(i, None)
            take(self._piece(i) if piece is None else piece)

        import numpy as np  # here, not at the top: see Synthesis

        # Every sample copied once, into place: the helper's straight from its file.
        audio = np.empty(offset, dtype=np.int16)
        _gather(chunks, memoryview(audio).cast("B"), helper)
        self.close()  # the library is free again, the helper reaped; what follows is Python
        timed = _timed_words(self._words, phonemes, owner, duration=offset / sr)
        phonemes = tuple(phonemes)
        if not any(p.stress for p in phonemes):
            # An espeak without stress marks on phoneme events (1.51 and older).
            phonemes = _cmudict_stress(timed, phonemes)
        speech = Speech(
            text=self._text,
            words=timed,
            phonemes=phonemes,
            duration=offset / sr,
            audio=audio,
            sample_rate=sr,
            backend="espeak",
        )
        if self._document is not None:
            speech = replace(speech, sentences=sentence_times(self._document, timed))
        return speech

    def _piece(self, i: int) -> _Piece:
        """Piece ``i`` spoken: its samples, its phonemes as (symbol, first sample, end
        sample, stress) within it, and the word index (into all words) of each."""
        start, end = self._pieces[i]
        local = self._locals[i]
        audio, events = self._engine.synth(self._text[start:end])
        word_at = _WordAt(self._text, self._words[local.start : local.stop], start, end)
        n = len(audio) // _SAMPLE_BYTES
        rows: list[tuple[str, int, int, int | None]] = []
        owner: list[int | None] = []
        for k, (_, position, sample, raw) in enumerate(events):
            following = events[k + 1][2] if k + 1 < len(events) else n
            begin = min(max(sample, 0), n)
            finish = min(max(following, begin), n)
            symbol, stress = _split_stress(raw)
            if symbol.startswith("_") or not symbol:
                # A pause: its position is the last word's, or one of the piece before.
                word = None
            else:
                j = word_at(start + position - 1)
                word = None if j is None else local[j]
            owner.append(word)
            rows.append((symbol or raw, begin, finish, stress))
        symbols = [row[0] for row in rows]
        _share_merged(owner, symbols, 0, local, self._words, self._engine.phoneme_count)
        return audio, rows, owner


class _Span:
    """Samples the helper wrote: ``size`` bytes from ``begin`` in its file."""

    __slots__ = ("begin", "size")

    def __init__(self, begin: int, size: int) -> None:
        self.begin, self.size = begin, size

    def __len__(self) -> int:
        return self.size


# A piece's samples are bytes (16-bit, native order) until the speech is put together.
_Piece = tuple[bytearray | _Span, list[tuple[str, int, int, int | None]], list[int | None]]
_SAMPLE_BYTES = 2


def _gather(chunks: Sequence[bytearray | _Span], into: memoryview, helper: _Helper | None) -> None:
    """Copy the pieces' samples one after the other into ``into`` (as many bytes as they have).

    Spans are read from the helper's file straight into place: no buffer of their own
    (4.5 MB for the 615-word benchmark text) is filled and copied again.
    """
    at = 0
    for chunk in chunks:
        size = len(chunk)
        if isinstance(chunk, _Span):
            helper.read_into(into[at : at + size], chunk.begin)
        else:
            into[at : at + size] = chunk
        at += size


def _may_fork(engine: _Engine, voice: str, pieces: Sequence[tuple[int, int]]) -> bool:
    """Whether a synthesis of ``pieces`` may be shared with a forked copy of this process."""
    processes = os.environ.get("ASA_ESPEAK_PROCESSES", "").strip()
    if processes not in ("", "1", "2"):
        raise ParameterError(
            f"ASA_ESPEAK_PROCESSES={processes!r}: give 1 (speak in this process only) or 2 "
            "(the default: a long text in two), or unset it"
        )
    if processes == "1" or len(pieces) < 2:
        return False
    if sum(end - start for start, end in pieces) < PARALLEL_MIN_CHARS:
        return False
    # Only the steady variants of the plain voices are known to speak every piece alike
    # whatever came before (breath, echo and Klatt variants carry filter state over).
    if not engine.steady or voice.partition("+")[2]:
        return False
    if not sys.platform.startswith("linux") or not hasattr(os, "fork"):
        return False
    # A fork copies one thread: another one's locks would stay held in the copy.
    if _other_threads():
        return False
    # Workers of asa serve and asa batch (multiprocessing) never fork children of their own.
    workers = sys.modules.get("multiprocessing")
    return workers is None or (
        workers.parent_process() is None and not workers.current_process().daemon
    )


def _other_threads() -> bool:
    """Whether this process runs Python threads besides the calling one."""
    return threading.active_count() > 1


class _Helper:
    """A forked copy of this process that speaks pieces from the last one backwards.

    ``claims`` (shared memory) holds the next piece of the front and one past the last
    unclaimed piece: each process moves only its own end. Both may take the one piece
    where they meet; the result is the same either way. The copy writes its samples to an
    anonymous file as it goes, and its phonemes down a pipe when it has finished.
    """

    def __init__(self, synthesis: Synthesis) -> None:
        self._pid: int | None = None
        self._memory = mmap.mmap(-1, 16)  # anonymous, so shared with the copy
        self.claims = memoryview(self._memory).cast("q")
        self.claims[0], self.claims[1] = 0, len(synthesis._pieces)
        self._samples = _anonymous_file()
        self._read, write = os.pipe()
        parent = os.getpid()
        try:
            with warnings.catch_warnings():
                # Python 3.12+ warns of any thread at a fork; the only ones here are native
                # pools (OpenBLAS) that the copy never uses, with their own fork handlers.
                warnings.filterwarnings("ignore", _FORK_WARNING, DeprecationWarning)
                pid = os.fork()
        except BaseException:
            os.close(write)
            self._close()
            raise
        if pid == 0:
            _help(synthesis, self.claims, self._samples, write, parent)  # never returns
        os.close(write)
        self._pid = pid

    def results(self) -> dict[int, _Piece]:
        """The pieces the copy spoke (none if it failed), once it has finished.

        Their samples stay in the copy's file (:class:`_Span`, read by :meth:`read_into`):
        the message that lists them is the last thing the copy writes, so a whole message
        means whole samples, and its exit (the teardown of a copy of this process) is not
        waited for here but in :meth:`stop`.
        """
        received = []
        with os.fdopen(self._read, "rb", closefd=False) as stream:
            while block := stream.read(1 << 16):
                received.append(block)
        try:
            pieces = marshal.loads(b"".join(received))
            size = os.fstat(self._samples).st_size
        except Exception:
            return {}  # it failed before its message was whole (a crash, an error)
        spans = {
            i: (_Span(begin * _SAMPLE_BYTES, (end - begin) * _SAMPLE_BYTES), rows, owner)
            for i, (begin, end, rows, owner) in pieces.items()
        }
        if any(span.begin + span.size > size for span, _, _ in spans.values()):
            return {}  # never for a message of the copy's: its samples were written first
        return spans

    def read_into(self, buffer: memoryview, begin: int) -> None:
        """Fill ``buffer`` from byte ``begin`` of the copy's samples file."""
        at = 0
        while at < len(buffer):
            got = os.preadv(self._samples, [buffer[at:]], begin + at)
            if got <= 0:
                raise OSError("the samples file ended early")  # results() checked its size
            at += got

    def stop(self) -> None:
        """End the copy if it still runs, reap it and close what it shared."""
        if self._pid is not None:
            try:
                os.kill(self._pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
            self._reap()
        self._close()

    def _close(self) -> None:
        for fd in (self._read, self._samples):
            if fd is not None:
                os.close(fd)
        self._read = self._samples = None
        self.claims.release()
        self._memory.close()

    def _reap(self) -> int | None:
        pid, self._pid = self._pid, None
        if pid is None:
            return None
        try:
            _, status = os.waitpid(pid, 0)
        except ChildProcessError:
            return None
        return os.waitstatus_to_exitcode(status)


def _anonymous_file() -> int:
    """A file descriptor of a file with no name, in memory where the system allows."""
    try:
        return os.memfd_create("asa-espeak-samples", os.MFD_CLOEXEC)
    except (AttributeError, OSError):
        with tempfile.TemporaryFile() as stream:
            return os.dup(stream.fileno())


def _help(
    synthesis: Synthesis, claims: memoryview, samples_fd: int, write: int, parent: int
) -> None:
    # The copy: speak pieces from the back until the front reaches them, send them, exit.
    # It never returns, and never runs the parent's exit handlers (os._exit).
    status = 1
    try:
        signal.signal(signal.SIGINT, signal.SIG_IGN)  # the parent answers Ctrl+C
        _end_with(parent)
        most = limit("duration") * synthesis._engine.sample_rate
        done = {}
        written = 0  # samples in the file
        while True:
            j = claims[1] - 1
            if j < claims[0]:
                break
            claims[1] = j
            audio, rows, owner = synthesis._piece(j)
            _write_all(samples_fd, audio)
            samples = len(audio) // _SAMPLE_BYTES
            done[j] = (written, written + samples, rows, owner)
            written += samples
            if written > most:
                break  # the speech is too long: the parent finds where, and says so
        with os.fdopen(write, "wb") as stream:
            # marshal: plain ints, strings, lists and tuples, and no code run on loading.
            stream.write(marshal.dumps(done))
        status = 0
    except BaseException:
        pass
    finally:
        os._exit(status)


def _write_all(fd: int, data) -> None:
    view = memoryview(data)
    while view:
        view = view[os.write(fd, view) :]


def _end_with(parent: int) -> None:
    # Linux: the copy gets SIGKILL when the process that forked it ends, however it ends.
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(_PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
    except (OSError, AttributeError):
        pass
    if os.getppid() != parent:  # it ended before the line above
        os._exit(1)


def _cmudict_stress(
    words: tuple[TimedWord, ...], phonemes: tuple[TimedPhoneme, ...]
) -> tuple[TimedPhoneme, ...]:
    """cmudict's vowel stress put on each word's vowels where the counts agree, else None."""
    from asa.lexical import pronounce

    vowels: dict[int, list[int]] = {}
    for k, p in enumerate(phonemes):
        if p.word is not None and p.stress is not None:
            vowels.setdefault(p.word, []).append(k)
    out = list(phonemes)
    for w, ks in vowels.items():
        phones, _ = pronounce(words[w].text)
        stresses: list[int | None] = [int(p[-1]) for p in phones if p[-1].isdigit()]
        if len(stresses) != len(ks):
            stresses = [None] * len(ks)
        for k, stress in zip(ks, stresses, strict=True):
            out[k] = replace(out[k], stress=stress)
    return tuple(out)


def _timed_words(
    tokens: Sequence[SpokenWord],
    phonemes: Sequence[TimedPhoneme],
    owner: Sequence[int | None],
    *,
    duration: float,
) -> tuple[TimedWord, ...]:
    """Timed words from the phonemes each token owns (``owner``, aligned with ``phonemes``)."""
    spans: dict[int, list[int]] = {}
    for k, token in enumerate(owner):
        if token is not None:
            spans.setdefault(token, []).append(k)
    words = []
    last_end = 0.0
    for i, token in enumerate(tokens):
        ks = spans.get(i)
        if ks:
            start = phonemes[ks[0]].start
            end = max(phonemes[k].end for k in ks)
        else:
            # espeak said nothing for it (rare): a zero-length word where it would be.
            start = end = min(last_end, duration)
        words.append(TimedWord(token.text, token.start, token.end, start, end))
        last_end = max(last_end, end)
    return tuple(words)
