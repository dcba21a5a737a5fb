"""Config loading and validation: one YAML loader, frame-wide refusals, the JSON
schema, then each study's own checks.

A rejected config raises :class:`ConfigError` with one message that names the
key path, the bad value and what is allowed, e.g.::

    config error at central_difference.cases[0].dt: -0.04 is not allowed; must be > 0

What the frame guarantees for every study (before a study's ``validate`` runs):

* :func:`load_yaml` reads YAML 1.2 numbers (``1e10`` is a float, ``010`` is 10),
  refuses a duplicated key (naming the key and both lines) and reports a syntax
  error with its line and column;
* :func:`check_values` refuses NaN and +-infinity anywhere, integers too large
  for a float, and strings with control characters (a newline in an id);
* the schema check treats ``type: integer`` strictly, but converts an exact
  integral float (``100.0`` -> ``100``) in place, so a study always sees ``int``;
  ``pattern`` must match the whole string; ``strictlyDecreasing: true`` (an
  extension keyword) asks for a strictly decreasing list (convergence steps);
* :func:`check_budget` is the one form of a cost-estimate refusal.
"""

from __future__ import annotations

import copy
import hashlib
import json
import math
import re
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import yaml

if TYPE_CHECKING:
    from jsonschema.exceptions import ValidationError

__all__ = [
    "ConfigError", "ConfigFileError", "Cost", "StudyStop", "check_budget", "check_costs", "check_values",
    "config_digest", "format_path", "load_config", "load_yaml", "merge_config", "parse_yaml",
    "quick_keys", "set_integers", "validate_schema",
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


class StudyStop(ConfigError):
    """A valid input that a study's method cannot handle, found while computing.

    Raised where the numerical method fails (no solution at a start point, a root
    scan without roots, a grid that misses the system), with the input key to
    change: the CLI and the workflow print it as one line and exit 2, no traceback::

        study stopped at nonlinear_transmissibility.forced_response.omega: [10, 600]:
        the grid lies entirely above the natural frequency 3.2 rad/s; widen it
    """

    def __init__(self, path: str, value: Any, message: str):
        self.path, self.value, self.allowed = path, value, message
        shown = json.dumps(value) if _jsonable(value) else repr(value)
        if len(shown) > 200:
            shown = shown[:197] + "..."
        ValueError.__init__(self, f"study stopped at {path}: {shown}: {message}")


class ConfigFileError(ConfigError):
    """A config file that cannot be read: the message says where (file, line, column)."""

    def __init__(self, where: str, problem: str, value: Any = MISSING):
        self.path, self.value, self.allowed = where, value, problem
        ValueError.__init__(self, f"config error at {where}: {problem}")


def check_budget(path: str, value: Any, estimate: float, budget: float, budget_key: str,
                 largest: float | str, *, what: str = "cost", unit: str = "") -> None:
    """Refuse a size whose cost ``estimate`` exceeds ``budget`` (the value of ``budget_key``).

    ``path`` is the dotted key of the size the user set and ``value`` its value;
    ``largest`` is the largest value of that key within the budget (a number, or
    words when several keys share the budget). The message gives the estimate,
    the budget key and the largest allowed value::

        config error at feeder_bowl.frf.n_points: 1000000000 is not allowed; estimated
        memory 2.4e+10 B exceeds the budget feeder_bowl.budget.max_bytes = 2e+09 B;
        largest allowed value: 83333333

    A non-finite estimate (an overflow) is refused too.
    """
    est, bud = float(estimate), float(budget)
    if math.isfinite(est) and est <= bud:
        return
    largest_text = f"{largest:.10g}" if isinstance(largest, int | float) else str(largest)
    u = f" {unit}" if unit else ""
    raise ConfigError(path, value, f"estimated {what} {est:.3g}{u} exceeds the budget "
                                   f"{budget_key} = {bud:.3g}{u}; largest allowed value: "
                                   f"{largest_text}")


@dataclass(frozen=True)
class Cost:
    """One size's share of a study's cost estimate (see :func:`check_costs`).

    ``path``/``value``: the key a user set and its value; ``estimate``: its
    share of the cost; ``scaling``: how the share grows with the value,
    ``"linear"`` (a count, a number of points, or a list whose length counts:
    largest allowed value or length reported) or ``"inverse"`` (a time step:
    smallest allowed value reported).
    """

    path: str
    value: Any
    estimate: float
    scaling: str = "linear"


def check_costs(costs: list[Cost], budget: float, budget_key: str, *,
                what: str = "cost", unit: str = "") -> None:
    """Refuse a config whose total cost estimate (the sum of ``costs``) exceeds ``budget``.

    The refusal names the size with the largest share, the estimate, the budget
    key and the value of that size which would fit with every other size
    unchanged (largest, or smallest for an ``"inverse"`` size such as a step).
    """
    total = sum(float(c.estimate) for c in costs)
    if math.isfinite(total) and total <= float(budget):
        return
    worst = max(costs, key=lambda c: float(c.estimate))
    share = float(worst.estimate)
    room = float(budget) - (total - share)
    x = worst.value
    u = f" {unit}" if unit else ""
    if not (room > 0 and math.isfinite(share) and share > 0):
        tail = "the other sizes alone exceed it: reduce them or raise the budget"
    elif worst.scaling == "inverse":
        tail = f"smallest allowed value: {float(x) * share / room:.4g}"
    elif isinstance(x, list | tuple):
        tail = f"largest allowed length: {int(len(x) * room // share)} (now {len(x)})"
    elif isinstance(x, int):
        tail = f"largest allowed value: {int(x * room // share)}"
    else:
        tail = f"largest allowed value: {float(x) * room / share:.4g}"
    raise ConfigError(worst.path, x, f"estimated {what} {total:.3g}{u} exceeds the budget "
                                     f"{budget_key} = {float(budget):.3g}{u}; {tail}")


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


# ----------------------------------------------------------------------------- YAML

_INT = "tag:yaml.org,2002:int"
_FLOAT = "tag:yaml.org,2002:float"


#: libyaml's parser where PyYAML has it (several times faster); resolvers stay vibreport's
_BASE_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


class _Loader(_BASE_LOADER):
    """PyYAML's safe loader with YAML 1.2 (core schema) integers and floats.

    PyYAML follows YAML 1.1: ``1e10`` (no dot) is a string, ``010`` is octal 8,
    ``1_000`` and ``1:30`` are numbers. Here ``1e10`` and ``2E-3`` are floats,
    ``010`` is 10, ``0o17`` and ``0x1f`` are octal and hex, and underscores or
    colons make a string (which the schema then refuses with its key).
    """


_Loader.yaml_implicit_resolvers = {
    ch: [(tag, rx) for tag, rx in resolvers if tag not in (_INT, _FLOAT)]
    for ch, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
_Loader.add_implicit_resolver(
    _INT, re.compile(r"^(?:[-+]?[0-9]+|0o[0-7]+|0x[0-9a-fA-F]+)$"), list("-+0123456789"))
_Loader.add_implicit_resolver(
    _FLOAT, re.compile(r"""^(?:[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?
                        |[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))$""", re.VERBOSE),
    list("-+.0123456789"))


def _construct_int(loader: yaml.SafeLoader, node: yaml.ScalarNode) -> int:
    text = loader.construct_scalar(node)
    if text.startswith(("0o", "0x")):
        return int(text, 0)
    return int(text, 10)


_Loader.add_constructor(_INT, _construct_int)


def _where(mark, filename: str) -> str:
    return f"{filename}, line {mark.line + 1}, column {mark.column + 1}"


def _check_duplicates(node: yaml.Node, parts: list, filename: str) -> None:
    """Refuse a mapping that repeats a key (PyYAML would keep the last one silently)."""
    if isinstance(node, yaml.MappingNode):
        seen: dict[Any, yaml.Node] = {}
        for key_node, value_node in node.value:
            key = key_node.value if isinstance(key_node, yaml.ScalarNode) else repr(key_node)
            if key == "<<":
                continue
            if key in seen:
                first, again = seen[key].start_mark, key_node.start_mark
                if first.line == again.line:
                    lines = (f"line {first.line + 1}, columns {first.column + 1} and "
                             f"{again.column + 1}")
                else:
                    lines = f"lines {first.line + 1} and {again.line + 1}"
                raise ConfigFileError(format_path([*parts, key]),
                                      f"duplicate key {key!r} in {filename} ({lines}); "
                                      "keep one of them")
            seen[key] = key_node
            _check_duplicates(value_node, [*parts, key], filename)
    elif isinstance(node, yaml.SequenceNode):
        for i, item in enumerate(node.value):
            _check_duplicates(item, [*parts, i], filename)


def parse_yaml(text: str, filename: str = "<string>") -> Any:
    """Parse YAML text with the project's loader (see :class:`_Loader`).

    Raises :class:`ConfigFileError` for a syntax error (with line and column)
    and for a duplicated key (with the key path and both lines).
    """
    loader = _Loader(text)
    try:
        node = loader.get_single_node()
        if node is None:
            return None
        _check_duplicates(node, [], filename)
        return loader.construct_document(node)
    except yaml.MarkedYAMLError as err:
        mark = err.problem_mark or err.context_mark
        problem = " ".join(x for x in (err.problem, f"({err.context})" if err.context else "")
                           if x) or "invalid YAML"
        where = _where(mark, filename) if mark is not None else filename
        raise ConfigFileError(where, f"YAML syntax error: {problem}") from None
    except yaml.YAMLError as err:
        raise ConfigFileError(filename, f"YAML error: {err}".replace("\n", " ")) from None
    finally:
        loader.dispose()


def load_yaml(path: str | Path) -> Any:
    """Read a YAML file with the project's loader; every failure is a :class:`ConfigFileError`.

    Used for every config and schema file (workflow start, CLI, tests).
    """
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise ConfigFileError(str(path), "no such file") from None
    except IsADirectoryError:
        raise ConfigFileError(str(path), "is a directory, not a file") from None
    except UnicodeDecodeError as err:
        raise ConfigFileError(str(path), f"not UTF-8 text (byte {err.start})") from None
    except OSError as err:
        raise ConfigFileError(str(path), f"cannot be read ({err.strerror})") from None
    return parse_yaml(text, str(path))


def load_config(*paths: str | Path, overrides: Mapping[str, Any] | None = None) -> dict:
    """Merge config files (later files win, nested sections merged) and ``overrides``.

    This is what the workflow uses in place of Snakemake's own YAML loader (which
    reads ``1e10`` as a string and gives no line numbers).
    """
    merged: dict[str, Any] = {}
    for path in paths:
        data = load_yaml(path)
        if data is None:
            data = {}
        if not isinstance(data, dict):
            raise ConfigFileError(str(path), "must be a mapping of study sections "
                                             f"(found a {type(data).__name__})")
        _merge_into(merged, data)
    if overrides:
        _merge_into(merged, dict(overrides))
    return merged


def workflow_config(workflow: Any, default: str | Path) -> dict:
    """The workflow's config read with :func:`load_config` (called from the Snakefile).

    The files are the ``configfile:`` default (unless ``--replace-workflow-config``
    or it is absent while ``--configfile`` names others) and then every
    ``--configfile``; ``--config KEY=VALUE`` overrides last, as Snakemake merges
    them. A file that cannot be read stops the workflow with one line
    ``vibreport: config error at <file, line, column or key>: ...``.
    """
    import sys

    settings = workflow.config_settings
    extra = [str(f) for f in (settings.configfiles or ())]
    files = [] if settings.replace_workflow_config else [str(default)]
    if extra and not Path(default).exists():
        files = []
    try:
        return load_config(*files, *extra, overrides=dict(settings.config or {}))
    except ConfigError as err:
        sys.exit(f"vibreport: {err}")


# ----------------------------------------------------------------------------- values

_CONTROL = re.compile(r"[\x00-\x1f\x7f]")
_MAX_INT = 2**63 - 1


def check_values(node: Any, parts: list | None = None) -> None:
    """Refuse what no study can use, anywhere in a config, before anything else.

    NaN and +-infinity (JSON Schema comparisons with NaN are all false, so a
    schema bound would let them through), integers beyond 64 bits (they
    overflow a float or a numpy array) and strings or keys with control
    characters (a trailing newline in an id breaks file names and tables).
    """
    parts = [] if parts is None else parts
    if isinstance(node, Mapping):
        for k, v in node.items():
            if not isinstance(k, str):
                raise ConfigError(format_path([*parts, str(k)]), k,
                                  "keys must be text (write the key in quotes)")
            if _CONTROL.search(k):
                raise ConfigError(format_path(parts) + f".{k!r}", k,
                                  "keys must not contain control characters")
            check_values(v, [*parts, k])
    elif isinstance(node, list | tuple):
        for i, v in enumerate(node):
            check_values(v, [*parts, i])
    elif isinstance(node, bool):
        return
    elif isinstance(node, float):
        if not math.isfinite(node):
            raise ConfigError(format_path(parts), node,
                              "must be a finite number (NaN and infinity are refused)")
    elif isinstance(node, int) and abs(node) > _MAX_INT:
        raise ConfigError(format_path(parts), node, f"must be at most {_MAX_INT} in size")
    elif isinstance(node, str) and _CONTROL.search(node):
        raise ConfigError(format_path(parts), node,
                          "must not contain control characters (newline, tab, ...)")


# ----------------------------------------------------------------------------- schema


def _is_strict_integer(checker, instance) -> bool:
    return isinstance(instance, int) and not isinstance(instance, bool)


def _full_pattern(validator, pattern, instance, schema):
    """``pattern`` must match the whole string (JSON Schema's own is a search)."""
    from jsonschema.exceptions import ValidationError

    if validator.is_type(instance, "string") and not re.fullmatch(pattern, instance):
        yield ValidationError(f"{instance!r} does not match {pattern!r}")


def _strictly_decreasing(validator, wanted, instance, schema):
    from jsonschema.exceptions import ValidationError

    if not (wanted and validator.is_type(instance, "array")):
        return
    for i in range(1, len(instance)):
        a, b = instance[i - 1], instance[i]
        if isinstance(a, int | float) and isinstance(b, int | float) and not b < a:
            yield ValidationError(f"entry [{i}] = {b} is not smaller than entry [{i - 1}] = {a}")
            return


_VALIDATOR: list = []


def _validator_class():
    """Draft 2020-12 with vibreport's three differences (built once, jsonschema imported here)."""
    if not _VALIDATOR:
        from jsonschema import Draft202012Validator, validators

        _VALIDATOR.append(validators.extend(
            Draft202012Validator,
            validators={"pattern": _full_pattern, "strictlyDecreasing": _strictly_decreasing},
            type_checker=Draft202012Validator.TYPE_CHECKER.redefine("integer",
                                                                    _is_strict_integer),
        ))
    return _VALIDATOR[0]


def _integral_float(err: ValidationError) -> bool:
    types = [err.validator_value] if isinstance(err.validator_value, str) else err.validator_value
    x = err.instance
    return (err.validator == "type" and "integer" in types and isinstance(x, float)
            and math.isfinite(x) and x.is_integer())


def _allowed(err: ValidationError) -> str:
    """Translate a jsonschema error into 'what is allowed'."""
    v, kw = err.validator_value, err.validator
    bounds = {"minimum": ">=", "exclusiveMinimum": ">", "maximum": "<=", "exclusiveMaximum": "<"}
    if kw in bounds:
        return f"must be {bounds[kw]} {v}"
    if kw == "type":
        types = [v] if isinstance(v, str) else v
        text = "must be of type " + " or ".join(types)
        if "integer" in types and isinstance(err.instance, float):
            text += " (a whole number)"
        if "number" in types and isinstance(err.instance, str):
            text += " (write numbers without quotes, e.g. 1.0e+10)"
        return text
    if kw == "enum":
        return "must be one of " + ", ".join(json.dumps(x) for x in v)
    if kw == "minItems":
        return f"must have at least {v} item(s)"
    if kw == "maxItems":
        return f"must have at most {v} item(s)"
    if kw == "pattern":
        return f"must match the pattern {v} (the whole text)"
    if kw == "uniqueItems":
        return "entries must be distinct"
    if kw == "strictlyDecreasing":
        return "must be strictly decreasing (each entry smaller than the one before): " + \
            err.message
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


def validate_schema(config: Mapping[str, Any], schema: str | Path | Mapping) -> list[list]:
    """The frame's checks of a whole config; raise :class:`ConfigError` on the first problem.

    First :func:`check_values` (no NaN or infinity anywhere, ...), then the
    JSON schema (types, ranges, unknown keys; the deepest error is reported).
    An exact integral float at a ``type: integer`` key is converted to ``int``
    in place, so what the studies see is an ``int``; returns the key paths
    converted (for :func:`set_integers` when a cached validation is replayed).
    """
    if not isinstance(schema, Mapping):
        schema = load_yaml(schema)
    check_values(config)
    validator = _validator_class()(schema)
    converted: list[list] = []
    for _ in range(100):  # each pass converts every integral float it finds
        errors = sorted(validator.iter_errors(config), key=_error_rank)
        integral = [e for e in errors if _integral_float(e)]
        if not integral:
            break
        for e in integral:
            converted.append(list(e.absolute_path))
            set_integers(config, [converted[-1]])
    if errors:
        raise _schema_error(errors[0])
    return converted


def set_integers(config: Any, paths: list[list]) -> None:
    """Convert the values at ``paths`` (lists of keys and indices) to ``int`` in place."""
    for path in paths:
        node = config
        for p in path[:-1]:
            node = node[p]
        node[path[-1]] = int(node[path[-1]])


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
