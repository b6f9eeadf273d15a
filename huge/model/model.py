"""The gesture model: induce gestures from inducements, save and load it as JSON."""

from __future__ import annotations

import bisect
import copy
import json
import math
from collections.abc import Callable, Iterable, Sequence
from pathlib import Path

import numpy as np

from huge._checks import finite_number
from huge.corpus.clip import Clip
from huge.errors import ModelError, ParameterError
from huge.face import FaceRules, rules_from_document
from huge.gestures import CHANNELS, KINDS, Gesture, Timeline
from huge.inducement import Inducement
from huge.model.distributions import FAMILIES, Bounded, sample
from huge.model.serialize import Checker, dumps, read_json, write_atomic
from huge.model.train import (
    MISSING,
    MOTION_VERSION,
    NONE,
    SCHEMA_VERSION,
    channel_gaps,
    motion_parameters,
    train_parameters,
)
from huge.motion_layer import MotionLayer
from huge.motion_layer import from_document as motion_layer_from_document

__all__ = ["FORMAT", "GestureModel", "load_model"]

#: The ``format`` field of a model file.
FORMAT = "huge-gesture-model"

_FIELDS = ("duration", "amplitude", "onset_anchor", "onset_start")
_CACHE_LIMIT = 200_000


def _witten_bell(counts: dict[str, int], parent: np.ndarray, classes: list[str]) -> np.ndarray:
    # P(c|h) = (n(h,c) + T(h) P(c|parent)) / (n(h) + T(h)), T(h) = distinct classes seen in h.
    row = np.array([counts.get(c, 0) for c in classes], dtype=float)
    total = row.sum()
    seen = float(np.count_nonzero(row))
    if total == 0:
        return parent.copy()
    return (row + seen * parent) / (total + seen)


class GestureModel:
    """A statistical model of gestures induced by timed, categorical events.

    Build one with :meth:`train` or :func:`load_model`; the constructor takes a model
    document (the parsed JSON) and validates it.

    Parameters
    ----------
    document : dict
        The model document (see ``corpora/README.md``, "The model file").
    source : str
        Where the document came from, for error messages.

    Attributes
    ----------
    classes : tuple of str
        ``none`` and every ``KIND:DIRECTION`` the model draws.
    order : tuple of str
        The backoff order of the inducement features.
    mirror : bool
        Whether each class shares its probabilities with its left-right mirror image
        (``backoff.mirror``, ``huge train --mirror``).

    Raises
    ------
    ModelError
        The document is malformed, of another schema version, or names unknown gesture
        kinds; the message names the field.
    """

    def __init__(self, document: dict, *, source: str = "model") -> None:
        self._adopt(copy.deepcopy(document), source)

    def _adopt(self, document: dict, source: str) -> None:
        # ``document`` becomes the model's own: nobody else may hold it.
        self._source = source
        self._document = document
        self._validate()
        self._build()

    @classmethod
    def _of_own(cls, document: dict, *, source: str) -> GestureModel:
        """The model of a document no one else holds (just parsed): no defensive copy."""
        model = cls.__new__(cls)
        model._adopt(document, source)
        return model

    # ----------------------------------------------------------------- construction

    @classmethod
    def train(
        cls,
        clips: Iterable[Clip],
        *,
        name: str,
        corpus: str | None = None,
        window: float = 0.5,
        progress: Callable[[Iterable[Clip]], Iterable[Clip]] | None = None,
        motion: Sequence[dict] | None = None,
        lead: Sequence[str] = (),
        mirror: bool = False,
    ) -> GestureModel:
        """Learn a model from clips (see :mod:`huge.model.train` for what is learnt).

        Parameters
        ----------
        clips : iterable of Clip
            Clips whose inducements carry features.
        name : str
            The model's name.
        corpus : str, optional
            The corpus name recorded in the provenance.
        window : float
            Seconds: the largest peak-to-anchor distance at which a gesture is credited to
            a word.
        progress : callable, optional
            Wraps the iterable of clips (e.g. a tqdm bar).
        motion : sequence of dict, optional
            The motion summaries of a corpus made of real motion (``NAME.motion.json``, see
            :func:`huge.motion.annotate.read_summaries`); they give the model its ``motion``
            section (:func:`huge.model.train.motion_parameters`).
        lead : sequence of str, optional
            Features put first in the backoff order (see
            :func:`huge.model.train.train_parameters`).
        mirror : bool, optional
            Tie each class to its left-right mirror image (see
            :func:`huge.model.train.train_parameters`); off by default.

        Returns
        -------
        GestureModel
            Exactly the model that :meth:`save` then :func:`load_model` gives back.
        """
        clips = list(clips)
        document = train_parameters(
            clips,
            name=name,
            corpus=corpus,
            window=window,
            progress=progress,
            lead=lead,
            mirror=mirror,
        )
        if motion:
            document["motion"] = motion_parameters(motion, clips, window=window)
        document = _calibrate_overlap(document, clips)
        document = _calibrate_rate(document, clips)
        # Through the canonical JSON, so a trained model and its reloaded file are identical.
        return cls(json.loads(dumps(document)), source=f"model {name!r}")

    def _validate(self) -> None:
        check = Checker(self._source)
        doc = self._document
        fmt = check.get(doc, "format", "", str)
        if fmt != FORMAT:
            raise check.fail("format", f"is {fmt!r}, not {FORMAT!r}; is this a huge model file?")
        version = check.get(doc, "schema_version", "", int)
        if version != SCHEMA_VERSION:
            raise ModelError(
                f"{self._source}: schema version {version}, but this huge reads version "
                f"{SCHEMA_VERSION}; retrain the model with `huge train`"
            )
        check.get(doc, "name", "", str)
        provenance = check.get(doc, "provenance", "", dict)
        check.get(provenance, "corpus", "provenance", str)
        check.get(provenance, "content_hash", "provenance", str)
        for key in ("clips", "words", "gestures"):
            check.count(provenance, key, "provenance")
        classes = check.get(doc, "classes", "", list)
        for k, name in enumerate(classes):
            check.check(name, f"classes[{k}]", str)
        if not classes or classes[0] != NONE:
            raise check.fail("classes", f"must start with {NONE!r}")
        if len(set(classes)) != len(classes):
            raise check.fail("classes", "lists a class twice")
        for k, name in enumerate(classes[1:], start=1):
            kind, _, direction = name.partition(":")
            if kind not in KINDS:
                raise check.fail(
                    f"classes[{k}]",
                    f"gesture kind {kind!r} is not registered (known: {', '.join(sorted(KINDS))})",
                )
            if direction not in KINDS[kind].directions:
                raise check.fail(f"classes[{k}]", f"unknown direction {direction!r} for {kind}")
        backoff = check.get(doc, "backoff", "", dict)
        order = check.get(backoff, "order", "backoff", list)
        for k, name in enumerate(order):
            check.check(name, f"backoff.order[{k}]", str)
        if len(set(order)) != len(order):
            raise check.fail("backoff.order", "lists a feature twice")
        smoothing = check.get(backoff, "smoothing", "backoff", str)
        if smoothing != "witten-bell":
            raise check.fail("backoff.smoothing", f"unknown smoothing {smoothing!r}")
        if "mirror" in backoff:
            # Optional: a model without it gives each side its own probability.
            check.get(backoff, "mirror", "backoff", bool)
        contexts = check.get(doc, "contexts", "", list)
        seen: set[tuple[str, ...]] = set()
        for k, entry in enumerate(contexts):
            where = f"contexts[{k}]"
            values = check.get(entry, "values", where, list)
            for j, value in enumerate(values):
                check.check(value, f"{where}.values[{j}]", str)
            if len(values) > len(order):
                raise check.fail(
                    f"{where}.values", f"has more values than backoff.order ({len(order)})"
                )
            key = tuple(values)
            if key in seen:
                raise check.fail(f"{where}.values", "repeats an earlier context")
            if key and key[:-1] not in seen:
                raise check.fail(f"{where}.values", "comes before (or without) its parent context")
            seen.add(key)
            counts = check.get(entry, "counts", where, dict)
            for name in counts:
                if name not in classes:
                    raise check.fail(f"{where}.counts", f"unknown class {name!r}")
                check.count(counts, name, f"{where}.counts")
        if () not in seen:
            raise check.fail("contexts", "lacks the empty context (values [])")
        gestures = check.get(doc, "gestures", "", dict)
        for name in classes[1:]:
            entry = check.get(gestures, name, "gestures", dict)
            if "lag_s" in entry:
                check.number(entry, "lag_s", f"gestures.{name}")
            if "cycles" in entry:
                self._check_cycles(check, entry, name)
            for field in _FIELDS:
                self._check_dist(
                    check,
                    check.get(entry, field, f"gestures.{name}", dict),
                    f"gestures.{name}.{field}",
                )
        peaks = check.get(doc, "peaks", "", dict)
        for kind in sorted({c.split(":", 1)[0] for c in classes[1:]}):
            if not KINDS[kind].returns:
                continue
            entry = check.get(peaks, kind, "peaks", dict)
            where = f"peaks.{kind}"
            parts = [
                check.number(entry, p, where, low=0.0, high=1.0)
                for p in ("early", "centre", "late")
            ]
            if abs(sum(parts) - 1) > 1e-3:
                raise check.fail(where, f"early + centre + late must be 1, got {sum(parts)!r}")
            spread = check.number(entry, "spread", where, low=0.0, high=0.45)
            check.number(entry, "centre_tolerance", where, low=0.0, high=spread)
        timing = check.get(doc, "timing", "", dict)
        check.number(timing, "min_gap_s", "timing", low=0.0)
        check.number(timing, "overlap_probability", "timing", low=0.0, high=1.0)
        if "rate_odds_factor" in timing:
            check.number(timing, "rate_odds_factor", "timing", low=0.1, high=10.0)
        # Optional: a model without the section has the motion layer off.
        self._motion_layer = motion_layer_from_document(doc.get("motion_layer"), check)
        # Optional: a model without the section gives the face layer's published rules.
        self._face_rules = rules_from_document(doc.get("face"), check)
        if "motion" in doc:
            self._check_motion(check, check.get(doc, "motion", "", dict))

    @staticmethod
    def _check_motion(check: Checker, motion: dict) -> None:
        # The optional section learnt from real motion; models without it load unchanged.
        version = check.get(motion, "version", "motion", int)
        if not 1 <= version <= MOTION_VERSION:
            raise check.fail(
                "motion.version", f"is {version}; this huge reads up to {MOTION_VERSION}"
            )
        check.number(motion, "duration_s", "motion", low=0.0)
        kinds = check.get(motion, "kinds", "motion", dict)
        for kind, entry in kinds.items():
            where = f"motion.kinds.{kind}"
            check.check(entry, where, dict)
            check.count(entry, "count", where)
            cycles = check.get(entry, "cycles", where, dict)
            for n in cycles:
                check.count(cycles, n, f"{where}.cycles")
            for field in ("amplitude", "duration"):
                if entry.get(field) is not None:
                    GestureModel._check_dist(
                        check, check.get(entry, field, where, dict), f"{where}.{field}"
                    )
        if "residual" in motion:
            residual = check.get(motion, "residual", "motion", dict)
            bands = check.get(residual, "bands_hz", "motion.residual", list)
            power = check.get(residual, "power_deg2_hz", "motion.residual", dict)
            for channel in CHANNELS:
                row = check.get(power, channel, "motion.residual.power_deg2_hz", list)
                if len(row) != len(bands) - 1:
                    raise check.fail(
                        f"motion.residual.power_deg2_hz.{channel}",
                        f"has {len(row)} bands, expected {len(bands) - 1}",
                    )

    @staticmethod
    def _check_cycles(check: Checker, entry: dict, name: str) -> None:
        # Optional: a class without it always has one cycle (every older model).
        where = f"gestures.{name}.cycles"
        if not KINDS[name.split(":", 1)[0]].returns:
            raise check.fail(where, "only a kind that returns (a nod, a tilt) has cycles")
        section = check.get(entry, "cycles", f"gestures.{name}", dict)
        counts = check.get(section, "counts", where, dict)
        for n in counts:
            if not (n.isdigit() and 1 <= int(n) <= 16):
                raise check.fail(f"{where}.counts", f"cycle count {n!r} is not 1..16")
            check.count(counts, n, f"{where}.counts")
        if not counts or sum(counts.values()) <= 0:
            raise check.fail(f"{where}.counts", "needs at least one gesture")
        check.number(section, "decay", where, low=0.0, high=0.95)

    @staticmethod
    def _check_dist(check: Checker, entry: dict, where: str) -> None:
        family = check.get(entry, "family", where, str)
        if family not in FAMILIES:
            raise check.fail(f"{where}.family", f"must be one of {', '.join(FAMILIES)}")
        values = {k: check.get(entry, k, where, float) for k in ("mu", "sigma", "low", "high")}
        try:
            Bounded(family, values["mu"], values["sigma"], values["low"], values["high"])
        except ParameterError as error:
            raise check.fail(where, str(error)) from None

    def _build(self) -> None:
        doc = self._document
        self.classes: tuple[str, ...] = tuple(doc["classes"])
        self.order: tuple[str, ...] = tuple(doc["backoff"]["order"])
        n_classes = len(self.classes)
        classes = list(self.classes)
        rows: dict[tuple[str, ...], int] = {}
        probabilities = []
        uniform = np.full(n_classes, 1.0 / n_classes)
        for entry in doc["contexts"]:
            key = tuple(entry["values"])
            parent = probabilities[rows[key[:-1]]] if key else uniform
            rows[key] = len(probabilities)
            probabilities.append(_witten_bell(entry["counts"], parent, classes))
        self._rows = rows
        self._prob = np.array(probabilities)
        self.mirror = bool(doc["backoff"].get("mirror", False))
        if self.mirror:
            # Each class and its mirror image share the mean of their probabilities (the
            # rows still sum to 1): the side of a gesture carries no information here.
            image = [
                classes.index(m) if m in classes else k
                for k, m in enumerate(_mirrored(c) for c in classes)
            ]
            self._prob = 0.5 * (self._prob + self._prob[:, image])
        factor = float(doc["timing"].get("rate_odds_factor", 1.0))
        cum = np.cumsum(_scale_odds(self._prob, factor), axis=1)
        cum[:, -1] = 1.0
        self._cum = cum
        self._rate_odds = factor
        self._cache: dict[tuple[str, ...], int] = {}
        self._defaults = (MISSING,) * len(self.order)

        params = {f: np.zeros((n_classes, 6)) for f in _FIELDS}
        returns = np.zeros(n_classes, dtype=bool)
        early = np.zeros(n_classes)
        centre = np.zeros(n_classes)
        spread = np.zeros(n_classes)
        tolerance = np.zeros(n_classes)
        self._cycles: list[tuple[np.ndarray, np.ndarray, float]] = [_ONE_CYCLE]
        self._kinds: list[tuple[str, str]] = [("", "")]
        self._channels: list[tuple[int, ...]] = [()]
        for k, name in enumerate(self.classes[1:], start=1):
            kind, direction = name.split(":", 1)
            self._kinds.append((kind, direction))
            weights = KINDS[kind].directions[direction]
            self._channels.append(
                tuple(j for j, c in enumerate(CHANNELS) if abs(weights.get(c, 0.0)) > 1e-12)
            )
            entry = doc["gestures"][name]
            self._cycles.append(_cycle_table(entry.get("cycles")))
            for field in _FIELDS:
                d = entry[field]
                dist = Bounded(d["family"], d["mu"], d["sigma"], d["low"], d["high"])
                params[field][k] = (dist.mu, dist.sigma, *dist.cdf_bounds(), dist.low, dist.high)
            if KINDS[kind].returns:
                peak = doc["peaks"][kind]
                returns[k] = True
                total = peak["early"] + peak["centre"] + peak["late"]
                early[k] = peak["early"] / total
                centre[k] = peak["centre"] / total
                spread[k] = peak["spread"]
                tolerance[k] = peak["centre_tolerance"]
        self._params = params
        self._returns = returns
        self._early = early
        self._centre = centre
        self._spread = spread
        self._tolerance = tolerance
        self._multi_cycle = any(len(values) > 1 or values[0] != 1 for values, _, _ in self._cycles)
        self._min_gap = float(doc["timing"]["min_gap_s"])
        self._overlap = float(doc["timing"]["overlap_probability"])

    # ----------------------------------------------------------------- properties

    @property
    def name(self) -> str:
        """The model's name."""
        return self._document["name"]

    @property
    def provenance(self) -> dict:
        """Training provenance: corpus, counts of clips, words and gestures, content hash."""
        return copy.deepcopy(self._document["provenance"])

    @property
    def motion(self) -> dict | None:
        """The section learnt from real motion (see :func:`huge.model.train.motion_parameters`),
        or None for a model trained on annotations alone."""
        section = self._document.get("motion")
        return copy.deepcopy(section) if section is not None else None

    def to_dict(self) -> dict:
        """A copy of the model document."""
        return copy.deepcopy(self._document)

    def to_json(self) -> str:
        """The canonical JSON text of the model (what :meth:`save` writes)."""
        return dumps(self._document)

    def save(self, path: str | Path) -> None:
        """Write the model to ``path`` as JSON, atomically."""
        write_atomic(path, self.to_json())

    @property
    def motion_layer(self) -> MotionLayer:
        """The continuous motion layer of the model file's optional ``motion_layer`` section
        (:mod:`huge.motion_layer`); off (:data:`huge.motion_layer.OFF`) when it has none."""
        return self._motion_layer

    @property
    def face_rules(self) -> FaceRules | None:
        """The face layer's parameters learnt from a corpus that annotates faces (the model
        file's optional ``face`` section, :func:`huge.face.fit_face_rules`); None when it
        has none, and the face layer then uses :data:`huge.face.DEFAULT_RULES`."""
        return self._face_rules

    @property
    def declares_motion_layer(self) -> bool:
        """Whether the model file has a ``motion_layer`` section (one with every ``sd`` 0
        declares a still layer; without the section a caller picks its own default)."""
        return "motion_layer" in self._document

    def distribution(self, class_name: str, field: str) -> Bounded:
        """The fitted distribution ``field`` (duration, amplitude, onset_anchor, onset_start)
        of a gesture class."""
        try:
            d = self._document["gestures"][class_name][field]
        except KeyError:
            raise ParameterError(
                f"no {field!r} distribution for class {class_name!r}; classes: "
                f"{', '.join(self.classes[1:])}"
            ) from None
        return Bounded(d["family"], d["mu"], d["sigma"], d["low"], d["high"], d.get("n", 0))

    # ----------------------------------------------------------------- inference

    def _row(self, key: tuple[str, ...]) -> int:
        rows = self._rows
        for level in range(len(key), -1, -1):
            row = rows.get(key[:level])
            if row is not None:
                break
        if len(self._cache) >= _CACHE_LIMIT:
            self._cache.clear()
        self._cache[key] = row
        return row

    def _context_rows(self, items: Sequence[Inducement]) -> np.ndarray:
        cache, order, defaults, find = self._cache, self.order, self._defaults, self._row
        out = []
        append = out.append
        for item in items:
            key = tuple(map(item.features.get, order, defaults))
            row = cache.get(key)
            append(find(key) if row is None else row)
        return np.array(out, dtype=np.intp)

    def class_probabilities(self, inducements: Sequence[Inducement]) -> np.ndarray:
        """Probability of each class (:attr:`classes`) per inducement.

        Returns
        -------
        ndarray, shape (n_inducements, n_classes)
            Rows sum to 1: the backed-off, Witten-Bell smoothed distribution of the longest
            context of each inducement seen in training.
        """
        items = list(inducements)
        if not items:
            return np.zeros((0, len(self.classes)))
        return self._prob[self._context_rows(items)]

    def class_probabilities_of_context(self, values: Sequence[str]) -> np.ndarray:
        """The class distribution of the longest seen prefix of ``values`` (feature values
        in backoff order); ``()`` gives the context-free distribution."""
        key = tuple(values)
        # Validation guarantees the empty context, so the loop always finds a row.
        row = self._rows[()]
        for level in range(len(key), 0, -1):
            if key[:level] in self._rows:
                row = self._rows[key[:level]]
                break
        return self._prob[row].copy()

    def induce(
        self,
        inducements: Sequence[Inducement],
        rng: np.random.Generator,
        *,
        duration: float | None = None,
        rate: float = 1.0,
    ) -> Timeline:
        """Draw a timeline of gestures for new inducements.

        Per inducement a class is drawn from its context's distribution; for a gesture its
        duration (s), amplitude (degrees), onset offset (s) and peak position are drawn, and
        it is placed so that its peak falls at the anchor (or start) plus the onset offset,
        then moved (or, when longer than the speech, shortened) to lie inside
        ``[0, duration]``. Gestures are then taken most likely first (by the probability
        of a gesture in their inducement's context, then in order of start), as an
        annotator places its surest cues first; one that would come less than the model's
        minimum gap before or after one already taken on a shared channel is *skipped* (not
        shortened: a shortened gesture would no longer be a draw from the learnt
        distributions). A gesture that would overlap one already taken on a shared channel
        is skipped too, unless a draw with the model's overlap probability keeps it: that
        probability is 0 when the training corpus has no overlaps.

        Parameters
        ----------
        inducements : sequence of Inducement
        rng : numpy.random.Generator
            The only source of randomness: the same seed gives the same timeline.
        duration : float, optional
            Length of the speech in seconds; the end of the last inducement by default.
        rate : float, optional
            Factor on the odds of "a gesture" against "none" on every inducement, > 0
            (keeping the mix of classes): above 1 the head moves more often
            (:func:`huge.animate.rate_factor` of an expressivity). Default 1, the model.

        Returns
        -------
        Timeline
            With ``meta["model"]`` set to the model's name.

        Raises
        ------
        ParameterError
            ``rng`` is not a numpy Generator, ``duration`` is negative or not finite, or
            ``rate`` is not a finite number > 0.
        """
        if not isinstance(rng, np.random.Generator):
            raise ParameterError(
                f"rng must be a numpy.random.Generator (np.random.default_rng(seed)), "
                f"got {type(rng).__name__}"
            )
        items = inducements if isinstance(inducements, (list, tuple)) else list(inducements)
        n = len(items)
        if duration is None:
            total = max((i.end for i in items), default=0.0)
        else:
            total = float(duration)
            if not math.isfinite(total) or total < 0:
                raise ParameterError(
                    f"duration must be a finite number of seconds >= 0, got {duration!r}"
                )
        rate = finite_number("rate", rate)
        if rate <= 0:
            raise ParameterError(f"rate must be a finite number > 0, got {rate!r}")
        meta = {"model": self.name}
        if n == 0 or total <= 0 or len(self.classes) == 1:
            return Timeline(gestures=(), duration=total, meta=meta)
        rows = self._context_rows(items)
        if rate == 1.0:
            cum = self._cum[rows]
        else:
            cum = np.cumsum(_scale_odds(self._prob[rows], self._rate_odds * rate), axis=1)
            cum[:, -1] = 1.0
        drawn = (rng.random(n)[:, None] >= cum).sum(axis=1)
        chosen = np.flatnonzero(drawn)
        if chosen.size == 0:
            return Timeline(gestures=(), duration=total, meta=meta)
        cls = drawn[chosen]
        u = rng.random((chosen.size, 6))
        starts = np.array([items[k].start for k in chosen], dtype=float)
        anchor_list = [items[k].anchor for k in chosen]
        anchored = np.array([a is not None for a in anchor_list], dtype=bool)
        refs = np.array(
            [s if a is None else a for s, a in zip(starts, anchor_list, strict=True)], dtype=float
        )
        params = self._params
        length = sample(params["duration"], cls, u[:, 0], True)
        amplitude = sample(params["amplitude"], cls, u[:, 1], True)
        onset = np.where(
            anchored,
            sample(params["onset_anchor"], cls, u[:, 2], False),
            sample(params["onset_start"], cls, u[:, 2], False),
        )
        peak = refs + onset
        returns = self._returns[cls]
        early = u[:, 3] < self._early[cls]
        late = u[:, 3] >= self._early[cls] + self._centre[cls]
        tol = self._tolerance[cls]
        magnitude = (tol + u[:, 4] * (self._spread[cls] - tol)) * length
        delta = np.where(returns, np.where(early, -magnitude, np.where(late, magnitude, 0.0)), 0.0)
        n_cycles = np.ones(chosen.size, dtype=int)
        decay = np.zeros(chosen.size)
        if self._multi_cycle:
            # Drawn only by models that learnt cycles, so older models draw as before.
            pick = rng.random(chosen.size)
            for j, k in enumerate(cls.tolist()):
                values, cum, mean_decay = self._cycles[k]
                n_cycles[j] = values[
                    min(int(np.searchsorted(cum, pick[j], side="right")), len(values) - 1)
                ]
                decay[j] = mean_decay if n_cycles[j] > 1 else 0.0
        # A multi-cycle gesture peaks in its first lobe: (D/2 + delta) / cycles after its start.
        start = np.where(returns, peak - (length / 2 + delta) / n_cycles, peak - length)
        fitted = np.minimum(length, total)
        delta = delta * (fitted / length)
        length = fitted
        start = np.clip(start, 0.0, total - length)
        keep_overlap = u[:, 5] < self._overlap
        accepted = self._accept(start, length, cls, keep_overlap, self._prob[rows[chosen], 0])
        kinds = self._kinds
        gestures = []
        for j in accepted:
            kind, direction = kinds[cls[j]]
            gestures.append(
                Gesture(
                    kind=kind,
                    direction=direction,
                    start=float(start[j]),
                    duration=float(length[j]),
                    amplitude=float(amplitude[j]),
                    delta=float(delta[j]),
                    cycles=int(n_cycles[j]),
                    decay=float(decay[j]),
                )
            )
        return Timeline(gestures=tuple(gestures), duration=total, meta=meta)

    def _accept(
        self,
        start: np.ndarray,
        length: np.ndarray,
        cls: np.ndarray,
        keep_overlap: np.ndarray,
        p_none: np.ndarray,
    ) -> list[int]:
        """Indices of the draws kept, in order of start (see :meth:`induce`)."""
        gap = self._min_gap
        taken: list[tuple[list[float], list[float]]] = [([], []) for _ in CHANNELS]
        accepted = []
        # Surest context first (lowest p(none)); ties, and equal contexts, by start.
        for j in np.lexsort((np.arange(start.size), start, p_none)).tolist():
            s = float(start[j])
            e = s + float(length[j])
            overlap = too_close = False
            for c in self._channels[cls[j]]:
                starts, ends = taken[c]
                at = bisect.bisect_left(starts, s)
                if at > 0:
                    overlap |= ends[at - 1] > s
                    too_close |= s < ends[at - 1] + gap
                if at < len(starts):
                    overlap |= starts[at] < e
                    too_close |= starts[at] < e + gap
            if (overlap and not keep_overlap[j]) or (too_close and not overlap):
                continue
            for c in self._channels[cls[j]]:
                starts, ends = taken[c]
                at = bisect.bisect_left(starts, s)
                starts.insert(at, s)
                ends.insert(at, e)
            accepted.append(j)
        return sorted(accepted, key=lambda j: (float(start[j]), j))

    # ----------------------------------------------------------------- reporting

    def summary(self) -> list[str]:
        """Human-readable lines: provenance, backoff order and per-class parameters."""
        doc = self._document
        p = doc["provenance"]
        lines = [
            f"model {doc['name']!r} (schema version {doc['schema_version']})",
            f"  trained on corpus {p['corpus']!r}: {p['clips']} clips, {p['words']} words, "
            f"{p['gestures']} gestures ({p.get('assigned_gestures', '?')} credited to a word)",
            f"  content hash {p['content_hash']}",
        ]
        info = doc["backoff"].get("information_bits", {})
        order = ", ".join(f"{f} ({info.get(f, 0.0):.3f} bits)" for f in self.order) or "none"
        lines.append(f"  backoff order (most informative first): {order}")
        dropped = [f for f in doc["backoff"].get("ranking", []) if f not in self.order]
        if dropped:
            lines.append(
                "  features not kept (cross-validated likelihood): "
                + ", ".join(f"{f} ({info.get(f, 0.0):.3f} bits)" for f in dropped)
            )
        lines.append(
            f"  contexts: {len(self._rows)} (Witten-Bell smoothing"
            + ("; left and right mirror-tied)" if self.mirror else ")")
        )
        base = self._prob[self._rows[()]]
        lines.append(
            "  class              p(context-free)  count  duration s (median)  "
            "amplitude deg (median)  onset s (median)"
        )
        for k, name in enumerate(self.classes):
            if k == 0:
                lines.append(f"  {name:<18} {base[k]:>15.4f}")
                continue
            entry = doc["gestures"][name]
            dur = self.distribution(name, "duration").median()
            amp = self.distribution(name, "amplitude").median()
            onset = self.distribution(name, "onset_anchor").median()
            lines.append(
                f"  {name:<18} {base[k]:>15.4f}  {entry['count']:>5}  {dur:>19.3f}  "
                f"{amp:>22.2f}  {_fixed(onset, 3):>16}"
            )
        for kind, peak in sorted(doc["peaks"].items()):
            lines.append(
                f"  {kind} peaks: early {peak['early']:.2f}, centred {peak['centre']:.2f}, "
                f"late {peak['late']:.2f}, |delta| up to {peak['spread']:.2f} D "
                f"({peak.get('annotated', 0)} annotated peaks)"
            )
        for name in self.classes[1:]:
            cycles = doc["gestures"][name].get("cycles")
            if cycles:
                total = sum(cycles["counts"].values())
                shares = " / ".join(
                    f"{n}: {100 * c / total:.0f} %" for n, c in sorted(cycles["counts"].items())
                )
                lines.append(f"  {name} cycles {shares}, decay {cycles['decay']:.2f} per cycle")
        timing = doc["timing"]
        lines.append(
            f"  minimum gap on a channel {timing['min_gap_s']:.3f} s, overlap probability "
            f"{timing['overlap_probability']:.3f}, rate odds factor "
            f"{timing.get('rate_odds_factor', 1.0):.3f}"
        )
        if self._motion_layer.enabled:
            lines.append(
                "  motion layer (sd deg / corner Hz): "
                + ", ".join(
                    f"{name} {m.sd:.2f} / {m.corner:.2f}"
                    for name, m in self._motion_layer.channels.items()
                )
            )
        if self._face_rules is not None:
            r = self._face_rules
            lines.append(
                f"  face (learnt): brow raise on emphasis {r.brow_emphasis:.2f}, with a head "
                f"gesture {r.brow_with_head:.2f}; frown on negation {r.frown_negation:.2f}; "
                f"gaze aversion {r.gaze_avert:.2f}; blink median {r.blink_median:.3f} s, "
                f"background every {r.blink_interval:.2f} s"
            )
        rates = doc.get("rates", {})
        if "gestures_per_minute" in rates:
            lines.append(f"  corpus gesture rate {rates['gestures_per_minute']:.1f} per minute")
        motion = doc.get("motion")
        if motion:
            lines.append(
                f"  real motion: {motion['clips']} clip(s), {motion['duration_s'] / 60:.1f} min"
            )
            for kind, entry in sorted(motion["kinds"].items()):
                amp = entry["amplitude_quantiles_deg"]["50"]
                dur = entry["duration_quantiles_s"]["50"]
                multi = sum(c for n, c in entry["cycles"].items() if n != "1")
                timing = entry.get("peak_to_anchor_s")
                when = (
                    f", peak {timing['mean']:+.3f} s from the stressed vowel (n={timing['n']})"
                    if timing
                    else ""
                )
                lines.append(
                    f"    {kind}: {entry['count']} ({entry['per_minute']:.1f}/min), median "
                    f"{amp:.1f} deg over {dur:.2f} s, {multi} with several cycles{when}"
                )
            residual = motion.get("residual")
            if residual:
                sd = ", ".join(f"{c} {residual['sd_deg'][c]:.2f}" for c in CHANNELS)
                lines.append(f"    motion between gestures: sd {sd} deg")
        return lines


_ONE_CYCLE = (np.array([1]), np.array([1.0]), 0.0)
_SIDES = {"left": "right", "right": "left"}


def _mirrored(name: str) -> str:
    """The class of ``name`` seen in a mirror: left and right swapped in its direction
    (``swing:up-left`` -> ``swing:up-right``; ``nod:up-down`` and ``none`` are their own)."""
    kind, colon, direction = name.partition(":")
    if not colon:
        return name
    return f"{kind}:" + "-".join(_SIDES.get(part, part) for part in direction.split("-"))


def _cycle_table(section: dict | None) -> tuple[np.ndarray, np.ndarray, float]:
    """(cycle counts, their cumulative probabilities, decay) of a class's ``cycles`` entry."""
    if section is None:
        return _ONE_CYCLE
    pairs = sorted((int(n), int(c)) for n, c in section["counts"].items() if int(c) > 0)
    values = np.array([n for n, _ in pairs])
    weights = np.array([c for _, c in pairs], dtype=float)
    cum = np.cumsum(weights / weights.sum())
    cum[-1] = 1.0
    return values, cum, float(section["decay"])


def _scale_odds(probabilities: np.ndarray, factor: float) -> np.ndarray:
    # Multiply the odds of "some gesture" against "none" by factor, keeping the mix of
    # gesture classes: a valid distribution for any factor > 0.
    if factor == 1.0:
        return probabilities
    gestures = probabilities[:, 1:].sum(axis=1)
    scaled = factor * gestures / (1.0 - gestures + factor * gestures)
    ratio = np.divide(scaled, gestures, out=np.ones_like(gestures), where=gestures > 0)
    out = probabilities.copy()
    out[:, 1:] *= ratio[:, None]
    out[:, 0] = 1.0 - out[:, 1:].sum(axis=1)
    return np.clip(out, 0.0, 1.0)


def _induced_count(document: dict, clips: list[Clip]) -> int:
    model = GestureModel(json.loads(dumps(document)), source="calibration")
    rng = np.random.default_rng(0)
    count = 0
    for clip in sorted(clips, key=lambda c: c.name):
        items = sorted(clip.inducements, key=lambda i: (i.start, i.end))
        count += len(model.induce(items, rng, duration=clip.duration))
    return count


def _calibrate_rate(document: dict, clips: list[Clip]) -> dict:
    """Set the odds factor that makes induction on the training words give the corpus rate.

    Per-word class probabilities are counted on a corpus in which gestures do not collide;
    induction draws every word independently and then skips draws that collide, so without
    a correction it would give fewer gestures than the corpus. A few fixed-point steps (a
    fixed seed, so training stays deterministic) find the factor on the odds of "a gesture"
    against "none" that restores the corpus's count. Class probabilities as reported and
    as evaluated (log-likelihood) are the uncorrected ones.
    """
    timing = document["timing"]
    target = document["provenance"]["gestures"]
    timing["rate_odds_factor"] = 1.0
    if target == 0 or len(document["classes"]) < 2:
        return document
    factor = 1.0
    for _ in range(4):
        induced = _induced_count(document, clips)
        if induced == 0 or abs(induced - target) <= 0.01 * target:
            break
        factor = min(max(factor * target / induced, 0.1), 10.0)
        timing["rate_odds_factor"] = factor
    return document


def _calibrate_overlap(document: dict, clips: list[Clip]) -> dict:
    """Set the probability of keeping an overlapping draw so the corpus's overlap rate returns.

    The corpus shows how often consecutive gestures on a channel overlap (``f``), not how
    often draws collide. Inducing on the training inducements with every overlap kept
    (a fixed seed, so training stays deterministic) gives the collision rate ``r`` of the
    model's own placement; keeping a fraction ``min(1, f / r)`` of the collisions then
    reproduces ``f``. A corpus without overlaps gives 0: no gesture ever collides.
    """
    timing = document["timing"]
    observed = timing["overlap_fraction"]
    if observed <= 0 or len(document["classes"]) < 2:
        timing["overlap_probability"] = 0.0
        timing["overlap_fraction_unchecked"] = 0.0
        return document
    probe = json.loads(dumps(document))
    probe["timing"]["overlap_probability"] = 1.0
    model = GestureModel(probe, source="calibration")
    rng = np.random.default_rng(0)
    gaps = []
    for clip in sorted(clips, key=lambda c: c.name):
        items = sorted(clip.inducements, key=lambda i: (i.start, i.end))
        gaps.extend(channel_gaps(model.induce(items, rng, duration=clip.duration).gestures))
    unchecked = float(np.mean(np.array(gaps) < 0)) if gaps else 0.0
    timing["overlap_fraction_unchecked"] = unchecked
    timing["overlap_probability"] = min(1.0, observed / unchecked) if unchecked > 0 else 1.0
    return document


def _fixed(value: float, digits: int) -> str:
    """``value`` with ``digits`` decimals, and no minus sign on a value that rounds to 0."""
    text = f"{value:.{digits}f}"
    return text[1:] if text.startswith("-") and float(text) == 0 else text


def load_model(path: str | Path) -> GestureModel:
    """Load and validate a model file.

    Parameters
    ----------
    path : str or Path
        A JSON model file written by :meth:`GestureModel.save` (``huge train``).

    Returns
    -------
    GestureModel

    Raises
    ------
    ModelError
        Missing, truncated or not JSON, of another schema version, or malformed (the message
        names the field).
    """
    path = Path(path)
    if path.is_dir():
        raise ModelError(
            f"{path} is a folder, not a model file; give a model's .json file (to make one "
            "from a corpus folder: huge train FOLDER -o model.json)"
        )
    if not path.exists():
        raise ModelError(
            f"{path}: no such model file; train one with `huge train CORPUS -o {path}`"
        )
    return GestureModel._of_own(read_json(path), source=str(path))
