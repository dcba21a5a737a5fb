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

import hashlib
import json
from collections.abc import Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any

import yaml

if TYPE_CHECKING:
    from jsonschema.exceptions import ValidationError

__all__ = ["ConfigError", "config_digest", "format_path", "load_yaml", "validate_schema"]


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
