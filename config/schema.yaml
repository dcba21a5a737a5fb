# JSON Schema (draft 2020-12) of config/config.yaml, validated when the workflow
# starts (workflow/rules/common.smk) and by `vibreport validate`.
# One top-level section per study, named by the study id. Every object sets
# additionalProperties: false, so a misspelt key is rejected with its path.
$schema: "https://json-schema.org/draft/2020-12/schema"
type: object
additionalProperties: false
$defs:
  positive: {type: number, exclusiveMinimum: 0}
  nonnegative: {type: number, minimum: 0}
  vector: {type: array, items: {type: number}, minItems: 1}
  matrix: {type: array, items: {$ref: "#/$defs/vector"}, minItems: 1}
  id: {type: string, pattern: "^[A-Za-z0-9_.-]+$"}
properties:
  # Study sections, in the order of config/config.yaml. Add a section above this line.
  # <<< end of study sections >>>
