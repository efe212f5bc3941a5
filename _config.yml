# Jupyter Book 1.x configuration of "The Rolling Tippe Top"
# (https://jupyterbook.org/en/stable/customize/config.html)
#
# The built site must be fully self-contained: no CDN, no fonts or scripts from
# the internet (tests/tools/browser_check.py fails on any request that does not
# go to the local server).

title: The Rolling Tippe Top
author: The ttlib authors
copyright: "2026"
logo: ""

only_build_toc_files: true
exclude_patterns:
  - .venv
  - _build
  - _vendor
  - tests
  - src
  - scripts
  - .ci
  - README.md
  # setup-env.sh's stamp in _vendor/ (html_extra_path copies honour these patterns)
  - .mathjax.stamp
  - .plotly.stamp
  - "**.ipynb_checkpoints"
  - .pytest_cache
  - .hypothesis
  - Thumbs.db
  - .DS_Store

# ------------------------------------------------------------------ execution
execute:
  # `bash scripts/build-book.sh` re-executes every notebook (force, not cache:
  # jupyter-cache keys on the cells' code only, so a change in src/ttlib would
  # render stale outputs).  The test run's build (`build-book.sh
  # --stored-outputs`) sets this to off and renders the stored outputs that its
  # nbval stage has just re-executed and compared.
  execute_notebooks: force
  timeout: 300              # seconds per cell
  allow_errors: false       # a cell raising an exception fails the build
  run_in_temp: false        # cwd is the notebook's folder (as for nbval)
  stderr_output: show

# ------------------------------------------------------------------ parsing
parse:
  myst_enable_extensions:
    - dollarmath
    - amsmath
    - colon_fence
    - deflist
    - html_image
  myst_url_schemes: [mailto, http, https]
  myst_dmath_double_inline: true

bibtex_bibfiles:
  - references.bib

# ------------------------------------------------------------------ HTML
html:
  use_repository_button: false
  use_edit_page_button: false
  use_issues_button: false
  use_multitoc_numbering: true
  home_page_in_navbar: true
  extra_footer: ""
  announcement: ""
  baseurl: ""
  comments:
    hypothesis: false
    utterances: false
  analytics:
    google_analytics_id: ""
    plausible_analytics_domain: ""

launch_buttons:
  notebook_interface: classic
  binderhub_url: ""
  jupyterhub_url: ""
  colab_url: ""
  deepnote_url: ""
  thebe: false

# ------------------------------------------------------------------ Sphinx
sphinx:
  extra_extensions:
    - sphinx_proof
  # book/_ext/ttbook_api.py: settings of the API reference (put on sys.path by Jupyter Book)
  local_extensions:
    ttbook_api: book/_ext
  config:
    # The effective extension list.  It is Jupyter Book 1.0.4's default list
    # plus sphinxcontrib.bibtex and sphinx_proof (as extra_extensions above),
    # MINUS sphinx_thebe: with Sphinx 7.4 sphinx_thebe's inline
    # `const THEBE_JS_URL = "https://unpkg.com/..."` is written twice into
    # every page (Sphinx re-adds body-only scripts registered after
    # Builder.init()), which is a SyntaxError in the browser console; thebe
    # (live code from a CDN + Binder) is off anyway.  Jupyter Book appends
    # sphinx_jupyterbook_latex and sphinx_multitoc_numbering itself.
    extensions:
      - sphinx_togglebutton
      - sphinx_copybutton
      - myst_nb
      - jupyter_book
      - sphinx_comments
      - sphinx_external_toc
      - sphinx.ext.intersphinx
      - sphinx_design
      - sphinx_book_theme
      - sphinxcontrib.bibtex
      - sphinx_proof
      # the API reference (book/api.md): autodoc + napoleon (numpydoc docstrings);
      # ttbook_api (book/_ext/, see local_extensions above) holds its nitpicky settings
      - sphinx.ext.autodoc
      - sphinx.ext.napoleon
      - ttbook_api
    # ---- API reference (book/api.md): how autodoc renders the docstrings
    autodoc_member_order: bysource
    autodoc_typehints: none        # the types are in the numpydoc Parameters/Returns sections
    autodoc_default_options:
      no-value: true               # a constant's repr (e.g. the errata records' LaTeX) is no documentation
    autodoc_preserve_defaults: true  # signatures show `records=ERRATA`, not the records' repr
    napoleon_google_docstring: false
    napoleon_numpy_docstring: true
    # ---- end of the API reference settings
    html_context:
      # pydata-sphinx-theme logs console.error("Got invalid theme mode: .")
      # on a first visit unless a default mode is set.
      default_mode: light
    language: en
    myst_dmath_double_inline: true
    numfig: true
    math_numfig: true
    myst_heading_anchors: 3
    # A cell that raises is a warning ("Executing notebook failed"), fatal with
    # -W; --keep-going still reports every other problem of the build. Show the
    # cell's traceback in the build log (not only in _build/html/reports/).
    nb_execution_show_tb: true
    # _vendor/ (filled by scripts/setup-env.sh) is copied to the root of the
    # HTML output, so MathJax ends up in _build/html/mathjax/.  It must not go
    # into html_static_path: Jupyter Book would inject every .js in _static
    # into every page.
    html_extra_path: ["_vendor"]
    # Sphinx prefixes a relative mathjax_path with "_static/", so this is
    # _static/../mathjax/tex-chtml.js, i.e. _build/html/mathjax/tex-chtml.js,
    # written relative to each page (../_static/../mathjax/... on nested pages).
    mathjax_path: ../mathjax/tex-chtml.js
    mathjax3_config:
      loader:
        # [tex]/... resolves next to tex-chtml.js, i.e. the local copy.
        load: ["[tex]/boldsymbol"]
      tex:
        packages:
          "[+]": ["boldsymbol"]
          # Without noundefined an unknown macro (e.g. \mathbbm) is a TeX
          # error (an <mjx-merror>), which the browser check fails on,
          # instead of being shown silently as red text.
          "[-]": ["noundefined"]
