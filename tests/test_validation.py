"""The shared input checks name the parameter and the accepted range.

``suspension_env.validation`` is private to the package (its public functions raise what it
raises); the module itself is under test here, so its names are the contract.
"""

from __future__ import annotations

import dataclasses
import math

import pytest

from suspension_env.validation import (
    check_choice,
    check_dataclass_fields,
    check_nonnegative,
    check_positive,
    check_range,
)


@pytest.mark.parametrize("bad", [0.0, -1.0, math.nan, math.inf, "3", None, True])
def test_check_positive_rejects_with_the_name(bad):
    with pytest.raises(ValueError, match=r"speed_mps must be a finite number > 0"):
        check_positive("speed_mps", bad)


def test_check_nonnegative_accepts_zero_and_rejects_negative():
    check_nonnegative("lag_s", 0.0)
    with pytest.raises(ValueError, match=r"lag_s must be a finite number >= 0, got -0.1"):
        check_nonnegative("lag_s", -0.1)


def test_check_range_reports_the_interval():
    check_range("rho", 1.0, -1.0, 1.0)
    with pytest.raises(ValueError, match=r"rho must lie in \[-1.0, 1.0\], got 1.5"):
        check_range("rho", 1.5, -1.0, 1.0)
    with pytest.raises(ValueError, match=r"\(0.0, 1.0\]"):
        check_range("fraction", 0.0, 0.0, 1.0, low_open=True)


def test_check_choice_lists_the_options():
    with pytest.raises(ValueError, match=r"road_class must be one of \['A', 'B'\], got 'Z'"):
        check_choice("road_class", "Z", ["A", "B"])


def test_check_dataclass_fields_names_class_and_field():
    @dataclasses.dataclass(frozen=True)
    class Params:
        mass: float = 1.0
        damping: float = 0.0
        offset: float = -2.0

        def __post_init__(self):
            check_dataclass_fields(self, nonnegative=("damping",), any_sign=("offset",))

    Params()
    with pytest.raises(ValueError, match=r"Params.mass must be a finite number > 0"):
        Params(mass=-1.0)
    with pytest.raises(ValueError, match=r"Params.damping"):
        Params(damping=-1.0)
    with pytest.raises(ValueError, match=r"Params.offset must be a finite number"):
        Params(offset=math.nan)


def test_resolve_params_defaults_and_rejects_another_type():
    from suspension_env.plants.quarter_car import QuarterCarParams
    from suspension_env.plants.tractor import TractorParams, linear_model
    from suspension_env.validation import resolve_params

    assert resolve_params(None, TractorParams) == TractorParams()
    with pytest.raises(TypeError, match="params must be a TractorParams, got QuarterCarParams"):
        linear_model(QuarterCarParams())
