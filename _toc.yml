# Table of contents (https://jupyterbook.org/en/stable/structure/toc.html)
format: jb-book
root: book/intro
parts:
  - caption: Overview
    chapters:
      - file: book/summary
      - file: book/notation
  - caption: Chapters
    numbered: true
    chapters:
      - file: book/01_vector_equations
      - file: book/02_coordinate_form
      - file: book/03_integrals
      - file: book/04_separation
      - file: book/05_lagrange_top
      - file: book/06_atlas
      - file: book/07_rolling_feasibility
      - file: book/08_inversion
      - file: book/09_folds
      - file: book/10_friction_laws
      - file: book/11_inversion_maps
  - caption: Back matter
    chapters:
      - file: book/appendix_errata
      - file: book/paper_map
      - file: book/using_ttlib
      - file: book/api
        sections:
          - file: book/api_foundations
          - file: book/api_motions
          - file: book/api_applications
      - file: book/reproducing
      - file: book/references
      - file: book/book_index
