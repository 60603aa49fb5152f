"""``shipwave tables`` and ``shipwave report``: the seed's tables beside ours, the validation summary,
the error against run time, and one HTML page with the figures.

* :mod:`.seed`    the values of the seed paper's Table I and Table III (``seed_tables.yaml``)
* :mod:`.tables`  table building (markdown + CSV + JSON), the error-against-run-time plot
* :mod:`.html`    the report page (self-contained: figures embedded)
* :mod:`.cli`     the command line
"""
