"""Config validation: one clear message naming key path, value and what is allowed."""

from __future__ import annotations

import copy

import pytest

from vibreport.config import ConfigError, config_digest, format_path
from vibreport.study import validate_config

SCHEMA = {
    "type": "object",
    "additionalProperties": False,
    "properties": {
        "toy": {
            "type": "object",
            "additionalProperties": False,
            "required": ["enabled", "mass_kg", "cases"],
            "properties": {
                "enabled": {"type": "boolean"},
                "mass_kg": {"type": "number", "exclusiveMinimum": 0},
                "method": {"enum": ["a", "b"]},
                "cases": {
                    "type": "array",
                    "items": {
                        "type": "object",
                        "additionalProperties": False,
                        "properties": {"dt": {"type": "number", "exclusiveMinimum": 0}},
                    },
                },
            },
        }
    },
}
GOOD = {"toy": {"enabled": False, "mass_kg": 2.0, "method": "a", "cases": [{"dt": 0.1}]}}


def _bad(path: list, value) -> dict:
    cfg = copy.deepcopy(GOOD)
    node = cfg
    for p in path[:-1]:
        node = node[p]
    node[path[-1]] = value
    return cfg


@pytest.mark.parametrize(
    ("path", "value", "message"),
    [
        (["toy", "mass_kg"], -1.0, "config error at toy.mass_kg: -1.0 is not allowed; must be > 0"),
        (["toy", "mass_kg"], "heavy", 'toy.mass_kg: "heavy" is not allowed; must be of type number'),
        (["toy", "cases", 0, "dt"], 0, "toy.cases[0].dt: 0 is not allowed; must be > 0"),
        (["toy", "method"], "c", 'toy.method: "c" is not allowed; must be one of "a", "b"'),
        (["toy", "masss_kg"], 1.0, "toy.masss_kg: 1.0 is not allowed; unknown key; allowed keys"),
    ],
)
def test_validate_config_names_key_value_and_allowed(path, value, message):
    with pytest.raises(ConfigError) as err:
        validate_config(_bad(path, value), SCHEMA)
    assert message in str(err.value)
    assert str(err.value).count("\n") == 0


def test_validate_config_missing_key_names_it():
    cfg = copy.deepcopy(GOOD)
    del cfg["toy"]["mass_kg"]
    with pytest.raises(ConfigError, match=r"config error at toy.mass_kg: a missing value is not allowed; this key is required"):
        validate_config(cfg, SCHEMA)


def test_validate_config_unknown_study_section():
    with pytest.raises(ConfigError, match="config error at nonsense: .*unknown key"):
        validate_config({**GOOD, "nonsense": {}}, SCHEMA)


def test_validate_config_accepts_good_config():
    validate_config(GOOD, SCHEMA)  # disabled study: no study module is imported


def test_format_path():
    assert format_path(["a", "b", 0, "c"]) == "a.b[0].c"
    assert format_path([]) == "<root>"


def test_config_digest_ignores_key_order_but_not_values():
    a = {"x": 1, "y": [1, 2]}
    b = {"y": [1, 2], "x": 1}
    assert config_digest(a) == config_digest(b)
    assert config_digest(a) != config_digest({"x": 2, "y": [1, 2]})


def test_repository_config_is_valid(default_config, schema):
    validate_config(default_config, schema)
