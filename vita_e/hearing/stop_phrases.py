"""The stop vocabulary: which phrases ask the arm to stop, read from YAML (``spec/stop_phrases.yaml``
and any file a user adds to it).

Phrases are kept as normalised word tuples, the form the detector matches on."""

from __future__ import annotations

import re
import unicodedata
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator

from vita_e.errors import InputError
from vita_e.fsm.shipped_files import spec_file

DEFAULT_PATH = spec_file("stop_phrases.yaml")

_APOSTROPHES = re.compile(r"['\u2019\u2018`]")
_NOT_WORD = re.compile(r"[\W_]+")  # any script's letters and digits make words
_RUNS = re.compile(r"(\w)\1{2,}")  # "stooop", "nooo": a letter three times or more is one letter


def fold(text: str) -> str:
    """Lower case, accents dropped ("Arrête" is "arrete", "Stój" is "stoj"); other scripts kept."""
    decomposed = unicodedata.normalize("NFKD", text.lower())
    return unicodedata.normalize("NFC", "".join(c for c in decomposed if not unicodedata.combining(c)))


def normalise_word(word: str) -> str:
    word = _APOSTROPHES.sub("", fold(word))
    return _RUNS.sub(r"\1", _NOT_WORD.sub("", word))


def words_of(text: str) -> tuple[str, ...]:
    """The normalised words of ``text``: lower case, accents dropped, apostrophes dropped ("don't"
    is "dont"), anything else that is not a letter or digit a word break, long letter runs
    shortened."""
    text = _APOSTROPHES.sub("", fold(text))
    return tuple(w for w in (_RUNS.sub(r"\1", w) for w in _NOT_WORD.split(text)) if w)


class _Examples(BaseModel):
    model_config = ConfigDict(extra="forbid")

    stop: list[str] = Field(default_factory=list)
    not_stop: list[str] = Field(default_factory=list)


class StopVocabularyFile(BaseModel):
    """One stop-vocabulary file, as written (see ``spec/stop_phrases.yaml`` for what each list means)."""

    model_config = ConfigDict(extra="forbid")

    version: int = 1
    stop: list[str] = Field(default_factory=list)
    hold: list[str] = Field(default_factory=list)
    initial: list[str] = Field(default_factory=list)
    not_stop: list[str] = Field(default_factory=list)
    anywhere: list[str] = Field(default_factory=list)
    respell: dict[str, str] = Field(default_factory=dict)
    examples: _Examples = Field(default_factory=_Examples)

    @field_validator("anywhere")
    @classmethod
    def _not_blank(cls, v: list[str]) -> list[str]:
        for i, text in enumerate(v):
            if not fold(text).strip():
                raise ValueError(f"item {i} ({text!r}) is blank")
        return v

    @field_validator("respell")
    @classmethod
    def _one_word_each(cls, v: dict[str, str]) -> dict[str, str]:
        for heard, meant in v.items():
            if len(words_of(heard)) != 1 or len(words_of(meant)) != 1:
                raise ValueError(f"{heard!r}: {meant!r} must be one word for one word")
        return v

    @field_validator("version")
    @classmethod
    def _known_version(cls, v: int) -> int:
        if v != 1:
            raise ValueError(f"version {v} is not supported (1 is)")
        return v

    @field_validator("stop", "hold", "initial", "not_stop")
    @classmethod
    def _phrases_have_words(cls, v: list[str]) -> list[str]:
        for i, phrase in enumerate(v):
            if not words_of(phrase):
                raise ValueError(f"item {i} ({phrase!r}) has no words")
        return v


@dataclass(frozen=True, slots=True)
class StopVocabulary:
    """The merged vocabulary, as normalised word tuples."""

    stop: tuple[tuple[str, ...], ...]
    hold: tuple[tuple[str, ...], ...]
    initial: tuple[tuple[str, ...], ...]  # hold phrases that count only where a phrase begins
    not_stop: tuple[tuple[str, ...], ...]
    anywhere: tuple[str, ...]  # stop words matched inside any text (scripts written without spaces)
    respell: dict[str, str]  # a recogniser's or a typist's spelling -> the word meant ("stawp": "stop")
    stop_examples: tuple[str, ...]
    not_stop_examples: tuple[str, ...]
    sources: tuple[str, ...]  # the files it was read from


def read_vocabulary_file(path: Path | str) -> StopVocabularyFile:
    """One file, validated; bad input is an :class:`InputError` naming the file and the field."""
    path = Path(path)
    try:
        data = yaml.safe_load(path.read_text())
    except OSError as exc:
        raise InputError(f"{path}: cannot read the stop vocabulary ({exc.strerror or exc})") from None
    except yaml.YAMLError as exc:
        raise InputError(f"{path}: not valid YAML ({str(exc).splitlines()[0]})") from None
    if not isinstance(data, dict):
        raise InputError(f"{path}: a stop vocabulary is a mapping with lists stop, hold, initial, not_stop, anywhere, examples and a respell mapping")
    try:
        return StopVocabularyFile.model_validate(data)
    except ValidationError as exc:
        err = exc.errors()[0]
        where = ".".join(str(p) for p in err["loc"])
        value = err.get("input")
        raise InputError(f"{path}: field {where}: {err['msg']} (value {value!r})") from None


def load_vocabulary(extra: Sequence[Path | str] = (), default: Path | None = DEFAULT_PATH) -> StopVocabulary:
    """The shipped vocabulary (unless ``default`` is None) with every file of ``extra`` added."""
    files = ([default] if default is not None else []) + list(extra)
    read = [read_vocabulary_file(f) for f in files]

    def merged(lists: Iterable[list[str]]) -> tuple[tuple[str, ...], ...]:
        return tuple(dict.fromkeys(words_of(p) for ps in lists for p in ps))

    return StopVocabulary(
        stop=merged(f.stop for f in read),
        hold=merged(f.hold for f in read),
        initial=merged(f.initial for f in read),
        not_stop=merged(f.not_stop for f in read),
        anywhere=tuple(dict.fromkeys(fold(t).strip() for f in read for t in f.anywhere)),
        respell={words_of(k)[0]: words_of(v)[0] for f in read for k, v in f.respell.items()},
        stop_examples=tuple(dict.fromkeys(e for f in read for e in f.examples.stop)),
        not_stop_examples=tuple(dict.fromkeys(e for f in read for e in f.examples.not_stop)),
        sources=tuple(str(f) for f in files),
    )
