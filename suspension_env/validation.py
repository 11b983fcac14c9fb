"""Argument checks shared by the package, the baselines and the agents: each error names the
parameter and the accepted range (``check_positive``, ``check_choice``, ``check_range``, …)."""

from __future__ import annotations

import dataclasses
import math
import numbers
from collections.abc import Iterable
from typing import Any, TypeVar

P = TypeVar("P")


def check_positive(name: str, value: float) -> None:
    """Raise ``ValueError`` unless ``value`` is a finite number > 0."""
    if not _is_finite_number(value) or value <= 0:
        raise ValueError(f"{name} must be a finite number > 0, got {value!r}")


def check_nonnegative(name: str, value: float) -> None:
    """Raise ``ValueError`` unless ``value`` is a finite number >= 0."""
    if not _is_finite_number(value) or value < 0:
        raise ValueError(f"{name} must be a finite number >= 0, got {value!r}")


def check_finite(name: str, value: float) -> None:
    """Raise ``ValueError`` unless ``value`` is a finite number."""
    if not _is_finite_number(value):
        raise ValueError(f"{name} must be a finite number, got {value!r}")


def check_range(
    name: str, value: float, low: float, high: float, *, low_open: bool = False
) -> None:
    """Raise ``ValueError`` unless ``low <= value <= high`` (``low < value`` if ``low_open``)."""
    if not _is_finite_number(value):
        raise ValueError(f"{name} must be a finite number in {_interval(low, high, low_open)}, "
                         f"got {value!r}")
    too_low = value <= low if low_open else value < low
    if too_low or value > high:
        raise ValueError(f"{name} must lie in {_interval(low, high, low_open)}, got {value!r}")


def check_choice(name: str, value: Any, choices: Iterable[Any]) -> None:
    """Raise ``ValueError`` unless ``value`` is one of ``choices``."""
    options = list(choices)
    if value not in options:
        raise ValueError(f"{name} must be one of {options}, got {value!r}")


def resolve_params(params: P | None, cls: type[P]) -> P:
    """``params``, or the default ``cls()`` when it is ``None``; ``TypeError`` for another type."""
    if params is None:
        return cls()
    if not isinstance(params, cls):
        raise TypeError(f"params must be a {cls.__name__}, got {type(params).__name__}")
    return params


def check_dataclass_fields(
    instance: Any, *, nonnegative: Iterable[str] = (), any_sign: Iterable[str] = ()
) -> None:
    """Check every float field of a parameter dataclass.

    Fields are required to be finite and > 0, except those listed in ``nonnegative`` (>= 0) and
    ``any_sign`` (finite only). The error names the class and the field.
    """
    nonnegative, any_sign = set(nonnegative), set(any_sign)
    cls = type(instance).__name__
    for field in dataclasses.fields(instance):
        value = getattr(instance, field.name)
        name = f"{cls}.{field.name}"
        if field.name in any_sign:
            check_finite(name, value)
        elif field.name in nonnegative:
            check_nonnegative(name, value)
        else:
            check_positive(name, value)


def _is_finite_number(value: Any) -> bool:
    # numbers.Real covers Python and NumPy scalars; bool is an int but never a physical quantity.
    return isinstance(value, numbers.Real) and not isinstance(value, bool) and math.isfinite(value)


def _interval(low: float, high: float, low_open: bool) -> str:
    return f"{'(' if low_open else '['}{low}, {high}]"
