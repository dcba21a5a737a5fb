"""config/config.yaml, config/schema.yaml and each study's inputs.yaml agree."""

from __future__ import annotations

import pytest

from vibreport.studies import available_studies
from vibreport.study import _same, get_path, load_inputs, load_printed


def _studies(default_config):
    return [s for s in default_config if s in available_studies()]


def test_every_config_section_is_a_study(default_config):
    assert set(default_config) <= set(available_studies())


def test_every_study_has_a_config_section_schema_and_rule(default_config, schema, repo):
    for study in available_studies():
        assert study in default_config, f"{study} has no section in config/config.yaml"
        assert study in schema["properties"], f"{study} has no section in config/schema.yaml"
        assert (repo / "workflow" / "rules" / f"{study}.smk").is_file()
        assert (repo / "templates" / "studies" / f"{study}.md.j2").is_file()


def test_inputs_yaml_defaults_equal_config(default_config):
    for study in _studies(default_config):
        section = default_config[study]
        for entry in load_inputs(study):
            value = get_path(section, entry["key"])
            assert _same(value, entry["default"]), f"{study}.{entry['key']}: {value} != default"


def test_schema_sections_are_closed_objects(schema):
    """Every object in the schema rejects unknown keys (a misspelt key must fail)."""

    def walk(node, path):
        if isinstance(node, dict):
            if node.get("type") == "object" and "properties" in node:
                assert node.get("additionalProperties") is False, f"{path} is open"
            for k, v in node.items():
                walk(v, f"{path}.{k}")
        elif isinstance(node, list):
            for i, v in enumerate(node):
                walk(v, f"{path}[{i}]")

    walk(schema["properties"], "properties")


@pytest.mark.parametrize("study", available_studies())
def test_printed_values_have_what_the_report_needs(study):
    for pid, entry in load_printed(study).items():
        assert entry.get("quantity"), f"{study}/{pid} has no quantity"
        assert "value" in entry, f"{study}/{pid} has no value"
        assert entry.get("where"), f"{study}/{pid} does not say where the source prints it"
