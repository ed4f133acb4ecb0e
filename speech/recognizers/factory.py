"""Choosing a recogniser: vosk when its model is found, otherwise the embedded pocketsphinx.

Why one place: the CLI, the channels and the benchmark all need the same rule for where the vosk
model lives (``--vosk-model``, then ``$CLARIFY_BT_VOSK_MODEL``, then ``~/.cache/vosk/``) and the
same one-line message when it is nowhere.
"""

from __future__ import annotations

import logging
import os
from pathlib import Path

from speech.errors import ModelNotFoundError, RecognizerError
from speech.recognizers.base import SpeechToText

log = logging.getLogger(__name__)

VOSK_MODEL_NAME = "vosk-model-small-en-us-0.15"
VOSK_MODEL_ENV = "CLARIFY_BT_VOSK_MODEL"
ENGINES = ("auto", "vosk", "pocketsphinx")


def vosk_cache_dir() -> Path:
    """Where ``fetch-model`` unpacks models and where we look last."""
    return Path.home() / ".cache" / "vosk"


def is_vosk_model(path: Path) -> bool:
    """A folder that looks like a vosk model (acoustic model + graph)."""
    return (path / "am" / "final.mdl").is_file() and (path / "graph").is_dir()


def vosk_model_candidates(vosk_model: str | os.PathLike[str] | None) -> list[tuple[str, Path]]:
    """(where it came from, path) in the order we look."""
    places: list[tuple[str, Path]] = []
    if vosk_model:
        places.append(("--vosk-model", Path(vosk_model).expanduser()))
    env = os.environ.get(VOSK_MODEL_ENV)
    if env:
        places.append((f"${VOSK_MODEL_ENV}", Path(env).expanduser()))
    places.append(("cache", vosk_cache_dir() / VOSK_MODEL_NAME))
    return places


def find_vosk_model(vosk_model: str | os.PathLike[str] | None = None) -> Path:
    """The vosk model folder, or :class:`ModelNotFoundError` naming every place we looked.

    An explicit ``vosk_model`` that is not a model is an error even when a cached one exists:
    the user asked for that folder.
    """
    places = vosk_model_candidates(vosk_model)
    if vosk_model:
        label, path = places[0]
        if is_vosk_model(path):
            return path
        raise ModelNotFoundError(f"{path} (from --vosk-model) is not a vosk model folder (no am/final.mdl); "
                                 f"get one with `clarify-bt fetch-model`")
    for _, path in places:
        if is_vosk_model(path):
            return path
    looked = ", ".join(f"{label} {path}" for label, path in places)
    raise ModelNotFoundError(f"no vosk model found (looked in: {looked}); download it with "
                             f"`clarify-bt fetch-model`, or use --engine pocketsphinx")


def make_recognizer(engine: str = "auto", vosk_model: str | os.PathLike[str] | None = None,
                    whisper_model: str | os.PathLike[str] | None = None, second_opinion: bool = True) -> SpeechToText:
    """A recogniser by name; ``auto`` is vosk when a model is found, else pocketsphinx.

    An engine with a rule in :data:`speech.recognizers.second_opinion.RULES` gets Whisper's second
    opinion when its model is found (:func:`speech.recognizers.whisper_model.find_whisper_model`)
    and ``second_opinion`` is on.
    Cheap: models load on the engine thread at the first utterance (or ``await stt.load()``).
    """
    if engine not in ENGINES:
        raise RecognizerError(f"unknown speech engine {engine!r}; choose one of {', '.join(ENGINES)}")
    if whisper_model:  # asked for by name: a wrong folder is an error whichever engine listens
        from speech.recognizers.whisper_model import find_whisper_model

        find_whisper_model(whisper_model)
    if engine == "pocketsphinx":
        from speech.recognizers.pocketsphinx_engine import PocketSphinxRecognizer

        return _with_second_opinion(PocketSphinxRecognizer(), whisper_model, second_opinion)
    if engine == "vosk" or vosk_model:
        path = find_vosk_model(vosk_model)
    else:
        try:
            path = find_vosk_model(None)
        except ModelNotFoundError as exc:
            log.info("%s; using pocketsphinx", exc)
            from speech.recognizers.pocketsphinx_engine import PocketSphinxRecognizer

            return _with_second_opinion(PocketSphinxRecognizer(), whisper_model, second_opinion)
    from speech.recognizers.vosk_engine import VoskRecognizer

    return _with_second_opinion(VoskRecognizer(path), whisper_model, second_opinion)


def _with_second_opinion(engine: SpeechToText, whisper_model: str | os.PathLike[str] | None,
                         second_opinion: bool) -> SpeechToText:
    """``engine`` wrapped with Whisper's second opinion, when it has a rule and a model is found."""
    from speech.recognizers.second_opinion import RULES, SecondOpinionRecognizer, WhisperListener
    from speech.recognizers.whisper_model import find_whisper_model

    if not second_opinion or engine.name not in RULES:
        return engine
    path = find_whisper_model(whisper_model, join=False)  # joined, if need be, on the listener's thread
    if path is None:
        log.info("no Whisper model installed: %s decides alone (no second opinion)", engine.name)
        return engine
    return SecondOpinionRecognizer(engine, WhisperListener(path))
