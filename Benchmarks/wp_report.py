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

    def splice(self, numbers):
        """Put this report's sections `numbers` (e.g. (4, 5)) and their summary
        lines into the existing DIR/work-precision.md in place of the old ones,
        leaving its other sections as they are. A summary line is replaced
        when it starts like a new one (up to its first ',' or ':')."""
        path = os.path.join(self.output, "work-precision.md")
        old = open(path, encoding="utf-8").read().split("\n")
        new = list(self.lines)

        def section(lines, k):
            at = [i for i, l in enumerate(lines) if l.startswith("## %d. " % k)][0]
            end = next((i for i in range(at + 1, len(lines)) if lines[i].startswith("## ")), len(lines))
            return at, end
        for k in numbers:
            a, b = section(old, k)
            c, d = section(new, k)
            old[a:b] = new[c:d]

        def key(line):
            cut = [i for i in (line.find(","), line.find(":")) if i > 0]
            return line[:min(cut)] if cut else line
        keys = [key(n) for n in self.summary]
        at = old.index("## Summary")
        end = next(i for i in range(at + 1, len(old)) if old[i].startswith("## "))
        body = old[at + 1:end]
        hits = [i for i, l in enumerate(body) if l.startswith("- ") and key(l) in keys]
        first = hits[0] if hits else len([l for l in body if l])
        body = [l for i, l in enumerate(body) if i not in hits]
        body[first + 1 if not hits else first:first + 1 if not hits else first] = self.summary
        old[at + 1:end] = body
        with open(path, "w", encoding="utf-8") as f:
            f.write("\n".join(old))

    def failed(self):
        """The checks that failed."""
        return [w for w, ok in self.checks if not ok]
