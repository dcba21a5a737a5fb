# Software environment of every rule, used only with `--sdm conda`.
# The default route (README) is a pip install of this repository into a venv.
channels:
  - conda-forge
dependencies:
  - python>=3.11
  - pip
  - pip:
      - -e ../..
