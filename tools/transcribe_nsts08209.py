#!/usr/bin/env python3
"""Transcribes the NSTS 08209 Vol. I slosh parameter and damping tables from the OCR text.

Faithful: every data line of each table's pages becomes one CSV row in source order. A row whose
tab-separated fields are all plain numbers is "ok"; any other row is "unreadable" and keeps its
raw text. Nothing is corrected here: proposed corrections go to tables/corrections.csv with the
original text and the evidence, for a reviewer.

Usage: tools/transcribe_nsts08209.py ../shared/references/nsts-08209-vol1-shuttle-performance-assessment-databook.txt
"""
import csv
import re
import sys
from pathlib import Path

DOC = "NSTS 08209 Volume I Revision B (March 16, 1999), Shuttle Performance Assessment Databook"

SLOSH_COLUMNS = [
    "fluid_volume_ft3", "surface_height_in", "surface_radius_in", "slosh_mass_slug",
    "slosh_xcg_from_surface_in", "lambda_gnc", "lambda_fcs"]
DAMPING_COLUMNS = ["tank_height_in", "damping_percent"]

# (file stem, title as printed at the start of the table, table number, kind)
TABLES = [
    ("lwt-lo2-slosh", "EXTERNAL LIGHTWEIGHT TANK LO2 SLOSH PARAMETER TABLE", "3.3.1.2.1", "slosh"),
    ("lwt-lh2-slosh", "EXTERNAL LIGHTWEIGHT TANK LH₂ SLOSH PARAMETER TABLE", "3.3.1.2.2", "slosh"),
    ("slwt-lo2-slosh", "EXTERNAL SUPER LIGHTWEIGHT TANK LO2 SLOSH PARAMETER TABLE", "3.3.1.2.3", "slosh"),
    ("slwt-lh2-slosh", "EXTERNAL SUPER LIGHTWEIGHT TANK LH₂ SLOSH PARAMETER TABLE", "3.3.1.2.4", "slosh"),
    ("four-baffle-lo2-damping", "FOUR BAFFLE LO₂ DAMPING TABLE", "3.3.1.3.1", "damping"),
    ("lwt-lh2-damping", "LWT LH₂ DAMPING TABLE", "3.3.1.3.2", "damping"),
    ("three-baffle-lo2-damping", "THREE BAFFLE LO₂ DAMPING TABLE", "3.3.1.3.3", "damping"),
    ("slwt-lh2-damping", "SLWT LH₂ DAMPING TABLE", "3.3.1.3.4", "damping"),
]
END_MARK = "ET LH₂ DEPLETION SEQUENCE"

# Pages whose OCR is garbled beyond single fields: rows that parse are still suspect. Evidence is
# stated per page; line numbers are those of the reference text.
GARBLED_PAGES = [
    ("lwt-lh2-slosh", 1029, 1067,
     "page garbled: both lambda columns print 1.3300 or 1.0000 where the pages before and after "
     "print 1.3521-1.3568 at neighbouring heights; volumes are out of order (20039.21 after "
     "26620.21) and rows are merged"),
    ("slwt-lh2-slosh", 1343, 1349,
     "page partly garbled: lambda prints 1.0000, 1.3500 or 1.3300 where the constant 1.3568 is "
     "expected, height 1121.0 appears twice and 1130.0 follows 1127.0 with a smaller radius step"),
]
NUMBER = re.compile(r"-?\d+\.\d+$")
DECIMAL_AS_SPACE = re.compile(r"\d+ \d+$")
DATA_LINE = re.compile(r"[0-9.\s/\-]+")


def sections(lines):
    starts = []
    for stem, title, number, kind in TABLES:
        idx = next(i for i, l in enumerate(lines) if l.strip() == title)
        starts.append((idx, stem, title, number, kind))
    starts.sort()
    end = next(i for i, l in enumerate(lines) if l.strip().startswith(END_MARK))
    for k, (idx, stem, title, number, kind) in enumerate(starts):
        stop = starts[k + 1][0] if k + 1 < len(starts) else end
        yield stem, title, number, kind, idx, stop


def metadata(lines, start, stop):
    text = " ".join(lines[start:stop])
    text = re.sub(r"\\mathsf\{([^}]*)\}", r"\1", text).replace("\\;", " ")
    meta = {}
    for key, pat in [("pressure_psig", r"PRESSURE\s*=\s*([\d.]+)\s*PSIG"),
                     ("density_lb_per_ft3", r"DENSITY\s*=\s*([\d.]+)\s*LBS/CU-FT"),
                     ("temperature_degF", r"TEMP\s*=\s*(-?[\d.]+)\s*DEG"),
                     ("sensor_location_in", r"SENSOR\s+LOCATION\s*=\s*([\d.]+)\s*IN")]:
        m = re.search(pat, text)
        if m:
            meta[key] = m.group(1)
    m = re.search(r"CRYO PRESSURIZED CASE FOR [A-Z0-9 ]+?(?= UPDATED|$)", text)
    if m:
        meta["case"] = m.group(0).strip()
    return meta


def mark_out_of_order(rows, column):
    """A readable row whose value in `column` breaks the strict increase between its readable
    neighbours, while those neighbours are in order, is suspect (monotonicity evidence)."""
    ok = [r for r in rows if r["status"] == "ok"]
    for k in range(len(ok)):
        v = float(ok[k][column])
        prev = float(ok[k - 1][column]) if k > 0 else None
        nxt = float(ok[k + 1][column]) if k + 1 < len(ok) else None
        bad_prev = prev is not None and not v > prev
        bad_next = nxt is not None and not v < nxt
        neighbours_in_order = prev is None or nxt is None or prev < nxt
        if (bad_prev or bad_next) and neighbours_in_order and not (bad_prev and prev is not None and k > 1
                                                                   and prev <= float(ok[k - 2][column])):
            ok[k]["status"] = "suspect"
            ok[k]["note"] = f"{column} out of order between its neighbours ({prev}, {nxt})"


def main(reference):
    lines = Path(reference).read_text(encoding="utf-8").splitlines()
    out = Path(__file__).resolve().parent.parent / "tables"
    out.mkdir(exist_ok=True)
    corrections = []
    for stem, title, number, kind, start, stop in sections(lines):
        columns = SLOSH_COLUMNS if kind == "slosh" else DAMPING_COLUMNS
        rows = []
        for i in range(start + 1, stop):
            raw = lines[i]
            if not raw.strip() or not DATA_LINE.fullmatch(raw.strip()) or not re.search(r"\d", raw):
                continue
            fields = [f.strip() for f in raw.strip().split("\t")]
            ok = len(fields) == len(columns) and all(NUMBER.match(f) for f in fields)
            row = {"row": len(rows) + 1, "source_line": i + 1}
            for c, f in zip(columns, fields if ok else [""] * len(columns)):
                row[c] = f
            row["status"] = "ok" if ok else "unreadable"
            row["raw"] = "" if ok else raw.strip().replace("\t", " | ")
            row["note"] = "" if ok else "fields not all plain numbers, or not " + str(len(columns)) + " of them"
            for page_stem, first, last, why in GARBLED_PAGES:
                if page_stem == stem and first <= i + 1 <= last and ok:
                    row["status"], row["note"] = "suspect", why
            rows.append(row)
            # A mechanical correction: a decimal point read as a space in a tab-separated field.
            on_garbled_page = any(p == stem and a <= i + 1 <= b for p, a, b, _ in GARBLED_PAGES)
            if not ok and len(fields) == len(columns) and not on_garbled_page:
                fixed = [f.replace(" ", ".") if DECIMAL_AS_SPACE.match(f) else f for f in fields]
                if all(NUMBER.match(f) for f in fixed):
                    corrections.append({
                        "table": stem, "row": row["row"], "source_line": i + 1,
                        "original": raw.strip().replace("\t", " | "),
                        "proposed": " | ".join(fixed),
                        "evidence": "tab-separated columns all present; the fields '"
                        + "', '".join(f for f in fields if DECIMAL_AS_SPACE.match(f))
                        + "' have the column's digits with a space where every other row prints the decimal point",
                    })
        mark_out_of_order(rows, columns[0])
        if kind == "slosh":
            mark_out_of_order(rows, columns[1])
        with open(out / f"{stem}.csv", "w", newline="", encoding="utf-8") as f:
            w = csv.DictWriter(f, fieldnames=["row", "source_line", *columns, "status", "note", "raw"],
                               lineterminator="\n")
            w.writeheader()
            w.writerows(rows)
        meta = metadata(lines, start, stop)
        with open(out / f"{stem}.meta.toml", "w", encoding="utf-8") as f:
            f.write(f'title = "{title}"\n')
            f.write(f'table = "Table {number}"\n')
            f.write(f'document = "{DOC}"\n')
            f.write('section = "3.3.1 ET Propellant Slosh Model"\n')
            f.write(f'source = "shared/references/{Path(reference).name}, lines {start + 1}-{stop}"\n')
            f.write(f'kind = "{kind}"\n')
            f.write(f"rows = {len(rows)}\n")
            f.write(f"unreadable_rows = {sum(r['status'] == 'unreadable' for r in rows)}\n")
            f.write(f"suspect_rows = {sum(r['status'] == 'suspect' for r in rows)}\n")
            for k, v in meta.items():
                f.write(f'{k} = "{v}"\n' if k == "case" else f"{k} = {v}\n")
            if "lo2" in stem and kind == "slosh":
                f.write('feedline_adjustment = "Heights and volumes exclude the feedline: 164.69777 ft^3 and '
                        'the height below station 963.44179 in were subtracted (section 3.3.1.2)"\n')
            if "lh2" in stem and kind == "slosh":
                f.write('feedline_adjustment = "None: the LH2 fill parameters include the feedline (section 3.3.1.2)"\n')
        print(f"{stem}: {len(rows)} rows, {sum(r['status'] == 'unreadable' for r in rows)} unreadable, "
              f"{sum(r['status'] == 'suspect' for r in rows)} suspect")
    with open(out / "corrections.csv", "w", newline="", encoding="utf-8") as f:
        w = csv.DictWriter(f, fieldnames=["table", "row", "source_line", "original", "proposed", "evidence"],
                           lineterminator="\n")
        w.writeheader()
        w.writerows(corrections)
    print(f"corrections proposed: {len(corrections)}")


if __name__ == "__main__":
    main(sys.argv[1])
