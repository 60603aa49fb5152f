"""The pipeline stages on the ``shipwave`` command line, and ``shipwave campaign``.

``shipwave campaign`` runs the Snakemake workflow of the repository
(``Snakefile``, ``config/config.yaml``) and ends by printing where the report is.
"""
import sys


def add_stage_parsers(sub):
    """Register ``extract``, ``compare``, ``tables``, ``report`` and ``campaign`` on the ``shipwave`` parser."""
    from .compare.cli import add_parser as compare
    from .extract.cli import add_parser as extract

    from .report.cli import add_parsers as tables_and_report

    extract(sub)
    compare(sub)
    tables_and_report(sub)
