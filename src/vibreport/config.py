"""Config errors, loading, digests and the JSON-schema check (a leaf: no vibreport imports).

A rejected config raises :class:`ConfigError` with one message that names the
key path, the bad value and what is allowed, e.g.::

    config error at central_difference.cases[0].dt: -0.04 is not allowed; must be > 0

:func:`validate_schema` checks a config against ``config/schema.yaml``; the study
runner's :func:`vibreport.study.validate_config` adds each study's own checks.
Importing this module is cheap (``yaml`` only; ``jsonschema`` when a schema is
checked), so studies and the workflow's start-up can use :class:`ConfigError`.
"""

from __future__ import annotations

import copy
import hashlib
import json
from collections.abc import Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any

import yaml

if TYPE_CHECKING:
    from jsonschema.exceptions import ValidationError

__all__ = [
    "ConfigError",
    "config_digest",
    "format_path",
    "load_yaml",
    "merge_config",
    "quick_keys",
    "validate_schema",
]


MISSING = object()  #: the value of a required key that is absent


class ConfigError(ValueError):
    """A config value that the workflow cannot use.

    Parameters
    ----------
    path : str
        Dotted key path (``central_difference.system.M``).
    value : object
        The offending value, as given by the user.
    allowed : str
        What would be accepted, in words.
    """

    def __init__(self, path: str, value: Any, allowed: str):
        self.path, self.value, self.allowed = path, value, allowed
        if value is MISSING:
            shown = "a missing value"
        else:
            shown = json.dumps(value) if _jsonable(value) else repr(value)
        if len(shown) > 200:
            shown = shown[:197] + "..."
        super().__init__(f"config error at {path}: {shown} is not allowed; {allowed}")


def _jsonable(value: Any) -> bool:
    try:
        json.dumps(value)
    except (TypeError, ValueError):
        return False
    return True


def format_path(parts) -> str:
    """Render a key path as ``a.b[0].c``."""
    out = ""
    for p in parts:
        if isinstance(p, int):
            out += f"[{p}]"
        else:
            out += f".{p}" if out else str(p)
    return out or "<root>"


#: libyaml's safe loader where PyYAML has it (same objects, several times faster)
_SAFE_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def load_yaml(path: str | Path) -> Any:
    with Path(path).open(encoding="utf-8") as fh:
        return yaml.load(fh, Loader=_SAFE_LOADER)


def _allowed(err: ValidationError) -> str:
    """Translate a jsonschema error into 'what is allowed'."""
    v, kw = err.validator_value, err.validator
    bounds = {"minimum": ">=", "exclusiveMinimum": ">", "maximum": "<=", "exclusiveMaximum": "<"}
    if kw in bounds:
        return f"must be {bounds[kw]} {v}"
    if kw == "type":
        return "must be of type " + (v if isinstance(v, str) else " or ".join(v))
    if kw == "enum":
        return "must be one of " + ", ".join(json.dumps(x) for x in v)
    if kw == "minItems":
        return f"must have at least {v} item(s)"
    if kw == "maxItems":
        return f"must have at most {v} item(s)"
    if kw == "pattern":
        return f"must match the pattern {v}"
    if kw == "const":
        return f"must be {json.dumps(v)}"
    if kw == "additionalProperties":
        allowed = sorted((err.schema.get("properties") or {}).keys())
        return "unknown key; allowed keys here: " + ", ".join(allowed)
    return err.message


def _schema_error(err: ValidationError) -> ConfigError:
    path = list(err.absolute_path)
    value = err.instance
    if err.validator == "required":
        missing = [k for k in err.validator_value if k not in err.instance]
        return ConfigError(format_path([*path, missing[0]]), MISSING, "this key is required")
    if err.validator == "additionalProperties":
        known = set((err.schema.get("properties") or {}).keys())
        extra = sorted(set(err.instance) - known)
        if extra:
            path.append(extra[0])
            value = err.instance[extra[0]]
    return ConfigError(format_path(path), value, _allowed(err))


def _error_rank(err: ValidationError):
    # deepest error first (most specific key), then a stable order
    return (-len(err.absolute_path), format_path(err.absolute_path), err.validator)


def validate_schema(config: Mapping[str, Any], schema: str | Path | Mapping) -> None:
    """Check ``config`` against a JSON schema; raise :class:`ConfigError` on the first problem.

    The deepest (most specific) error is reported: types, ranges, unknown keys.
    """
    from jsonschema import Draft202012Validator

    if not isinstance(schema, Mapping):
        schema = load_yaml(schema)
    validator = Draft202012Validator(schema)
    errors = sorted(validator.iter_errors(config), key=_error_rank)
    if errors:
        raise _schema_error(errors[0])


def config_digest(config: Any) -> str:
    """SHA-256 (first 16 hex digits) of the canonical JSON form of a config."""
    blob = json.dumps(config, sort_keys=True, separators=(",", ":"), default=str)
    return hashlib.sha256(blob.encode()).hexdigest()[:16]


def merge_config(base: Mapping[str, Any], *overlays: Mapping[str, Any]) -> dict[str, Any]:
    """``base`` with each overlay merged over it, as Snakemake merges ``--configfile`` files.

    Mappings merge key by key, recursively; any other value (numbers, lists)
    replaces the one before it. The inputs are not modified.
    """
    out = copy.deepcopy(dict(base))
    for over in overlays:
        _merge_into(out, over)
    return out


def _merge_into(node: dict[str, Any], over: Mapping[str, Any]) -> None:
    for key, value in over.items():
        if isinstance(value, Mapping) and isinstance(node.get(key), dict):
            _merge_into(node[key], value)
        else:
            node[key] = copy.deepcopy(value)


def _leaves(node: Any, prefix: str = "") -> list[tuple[str, Any]]:
    if isinstance(node, Mapping) and node:
        out = []
        for k, v in node.items():
            out += _leaves(v, f"{prefix}.{k}" if prefix else str(k))
        return out
    return [(prefix, node)]


def quick_keys(config: Mapping[str, Any], quick: Mapping[str, Any]) -> dict[str, list[str]]:
    """Per study, the dotted keys (``simulation.n_samples``) the quick build reduced.

    Empty unless ``config["quick"]`` is true. A key counts as reduced by the quick
    build when ``quick`` (the quick overlay, ``config/quick.yaml``) sets it and the
    effective config still holds that value; a key the user set to something else
    on top is the user's, and the report says so.
    """
    if not config.get("quick", False):
        return {}
    out: dict[str, list[str]] = {}
    for study, section in quick.items():
        if not isinstance(section, Mapping) or not isinstance(config.get(study), Mapping):
            continue
        keys = []
        for key, value in _leaves(section):
            node: Any = config[study]
            for part in key.split("."):
                node = node.get(part) if isinstance(node, Mapping) else None
            if node == value:
                keys.append(key)
        out[study] = sorted(keys)
    return out
