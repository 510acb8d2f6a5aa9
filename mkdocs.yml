# The manual (docs/) as a site: scripts/docs builds it into build/site/ with
# Debian's mkdocs and mkdocs-material, offline (no font or script fetched).
site_name: ocmb manual
site_description: Over-constrained multibody analysis and fault tolerance
docs_dir: docs
site_dir: build/site
use_directory_urls: true
strict: true
theme:
  name: material
  font: false            # the system's fonts: no Google Fonts request
  features:
    - navigation.sections
    - toc.integrate      # the page's headings in the left column: room for wide output
    - navigation.top
    - search.highlight
  palette:
    primary: blue grey
extra_css:
  - stylesheets/extra.css
extra:
  generator: false       # no "Made with Material" link
plugins:
  - search
markdown_extensions:
  - tables
  - toc:
      permalink: true
  - admonition
  - pymdownx.superfences
nav:
  - Home: index.md
  - Getting started:
      - Installation: installation.md
      - Tutorial: tutorial.md
  - Commands:
      - Command line: command-line.md
      - analyze: analyze.md
      - validate: validate.md
      - scan: scan.md
      - reliability: reliability.md
      - certify: certify.md
      - map: map.md
      - draw: draw.md
      - plot: plot.md
      - track: track.md
      - report: report.md
      - diff and merge: diff-merge.md
      - optimize: optimize.md
      - import: import.md
  - Concepts:
      - Faults and verdicts: faults.md
      - Capacity after faults: capacity.md
      - Reliability model: reliability-model.md
      - Certification's guarantee: certification.md
  - Reference:
      - Mechanism file format: file-format.md
      - Report keys: report-keys.md
      - Conventions and numerical choices: conventions.md
  - Library:
      - The C++ library: library.md
      - Python: python.md
  - Performance: performance.md
  - Development: development.md
