"""The campaign report: one self-contained HTML page (tables + figures embedded as PNG data URIs)."""
import base64
import html
from pathlib import Path

from .tables import _fmt

_CSS = """body{font-family:sans-serif;max-width:1100px;margin:2em auto;color:#222}
table{border-collapse:collapse;margin:0.5em 0 1.5em 0;font-size:0.85em}
th,td{border:1px solid #bbb;padding:3px 7px;text-align:right}th{background:#eee}
td:first-child,th:first-child{text-align:left}.notrun{color:#a00}img{max-width:100%;border:1px solid #ddd}
figure{margin:1em 0}figcaption{font-size:0.85em;color:#555}"""


def _table(t):
    head = "".join(f"<th>{html.escape(h)}</th>" for h in t["header"])
    body = []
    for r in t["rows"]:
        cls = ' class="notrun"' if any(str(c).startswith("not run") for c in r) else ""
        body.append(f"<tr{cls}>" + "".join(f"<td>{html.escape(_fmt(c))}</td>" for c in r) + "</tr>")
    return f"<h2>{html.escape(t['title'])}</h2>\n<table><tr>{head}</tr>\n" + "\n".join(body) + "</table>\n"


def _img(path, caption):
    p = Path(path)
    if not p.is_file():
        return f"<p class='notrun'>figure {html.escape(str(p))} is missing</p>"
    data = base64.b64encode(p.read_bytes()).decode("ascii")
    return (f"<figure><img src='data:image/png;base64,{data}' alt='{html.escape(caption)}'>"
            f"<figcaption>{html.escape(caption)} ({html.escape(str(p))})</figcaption></figure>")


def write_report(doc, path, title="shipwave campaign report", provenance=None):
    """Write the page for a ``tables.json`` document ``doc`` to ``path`` (atomically)."""
    from solver.io import write_text_atomic

    t = doc["tables"]
    parts = [f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{html.escape(title)}</title>"
             f"<style>{_CSS}</style></head><body><h1>{html.escape(title)}</h1>"]
    if provenance:
        parts.append("<p>" + html.escape(provenance) + "</p>")
    parts.append("<p>Rows marked <span class='notrun'>not run</span> are cases of the seed or of the campaign "
                 "configuration that have no result yet; no value is shown for them.</p>")
    parts.append(_table(t["validation_summary"]))
    parts.append(_table(t["error_vs_runtime"]))
    parts.append(_img(doc["figures"]["error_vs_runtime"], "error against run time"))
    if "front_convergence" in t:
        parts.append(_table(t["front_convergence"]))
    parts.append(_table(t["table_I"]))
    parts.append(_table(t["table_III"]))
    parts.append("<h2>Comparisons</h2>")
    for c in doc["comparisons"]:
        parts.append(f"<h3>{html.escape(c['case'])}, scale {html.escape(str(c['scale']))}: "
                     f"{html.escape(Path(c['metrics']).parent.name)}</h3>")
        for f in c["figures"]:
            parts.append(_img(f, f"{c['case']} scale {c['scale']}: {Path(f).stem}"))
    parts.append("</body></html>\n")
    write_text_atomic(path, "\n".join(parts))
    return Path(path)
