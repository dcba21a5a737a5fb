name: report

on:
  push:
  pull_request:
  workflow_dispatch:

jobs:
  test:
    runs-on: ubuntu-latest
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"
      - name: Tests (fast suite, then workflow and browser tests)
        run: bash .ci/run

  report:
    runs-on: ubuntu-latest
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"
      - name: Install
        run: python -m pip install -e ".[dev]"
      - name: Lint the workflow and the package
        run: |
          snakemake --lint
          snakefmt --check Snakefile workflow/rules
          ruff check src tests benchmarks
      - name: Build every study and the reports
        run: snakemake --cores 2
      - name: Nothing left to do
        run: snakemake -n | tee dryrun.txt && grep -q "Nothing to be done" dryrun.txt
      - uses: actions/upload-artifact@v4
        with:
          name: vibreport-results
          path: results/
          if-no-files-found: error
