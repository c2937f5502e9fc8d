"""The work-precision report as it is built: its markdown lines (printed as
they come), the summary lines put at its top, the exact-answer checks, and the
plots it saves beside it (DIR/images/wp-*.png)."""
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


class Report:
    """Collects the lines, tables, checks, summary lines and figures of the
    report; write() puts the summary before `summary_before` and writes
    DIR/work-precision.md."""

    def __init__(self, output, summary_before="## 1. Advection work-precision"):
        self.output = output
        self.summary_before = summary_before
        self.lines = []    # the report, as markdown lines
        self.checks = []   # (what, ok) exact-answer checks
        self.summary = []  # one line per finding, put at the top of the report
        os.makedirs(os.path.join(output, "images"), exist_ok=True)

    def say(self, line=""):
        """Print a line and add it to the report."""
        print(line, flush=True)
        self.lines.append(line)

    def table(self, header, rows):
        """A markdown table and a blank line."""
        self.say("| " + " | ".join(header) + " |")
        self.say("|" + "---|" * len(header))
        for r in rows:
            self.say("| " + " | ".join(str(c) for c in r) + " |")
        self.say()

    def check(self, what, ok):
        """Record (and print) an exact-answer check; failed() lists those that fail."""
        self.checks.append((what, bool(ok)))
        print("check: %s: %s" % (what, "ok" if ok else "FAILED"), flush=True)

    def note(self, line):
        """A finding for the summary at the top of the report."""
        self.summary.append(line)

    def figure(self, fig, name):
        """Save a matplotlib figure as images/<name> and link it from the report."""
        path = os.path.join(self.output, "images", name)
        fig.tight_layout()
        fig.savefig(path, dpi=100)
        plt.close(fig)
        self.say("![%s](images/%s)" % (name, name))
        self.say()

    def write(self):
        """DIR/work-precision.md: the lines, the summary inserted first."""
        lines = list(self.lines)
        at = lines.index(self.summary_before)
        lines[at:at] = ["## Summary", ""] + self.summary + [""]
        with open(os.path.join(self.output, "work-precision.md"), "w", encoding="utf-8") as f:
            f.write("\n".join(lines) + "\n")

    def failed(self):
        """The checks that failed."""
        return [w for w, ok in self.checks if not ok]
