"""Helpers shared by bench_speed.py and bench_accuracy.py.

Running LAMMPS with its peak memory, parsing the numbers LAMMPS prints at the end of a
run, describing the machine and the plugin that was measured, counting lattice
neighbours, and formatting markdown tables.  Nothing here knows about SPH.
"""

import concurrent.futures
import hashlib
import itertools
import math
import os
import platform
import re
import shutil
import subprocess
import time
from dataclasses import dataclass, field
from pathlib import Path

BENCH_DIR = Path(__file__).resolve().parent
REPO = BENCH_DIR.parent
VENV_BIN = REPO / ".venv" / "bin"
DEFAULT_LMP = VENV_BIN / "lmp"
DEFAULT_MPIRUN = VENV_BIN / "mpirun"
DEFAULT_PLUGIN_DIR = REPO / "build"
PLUGIN_NAME = "sphsolidplugin.so"


# ---------------------------------------------------------------- running


@dataclass
class Completed:
    """A finished child process."""

    command: list
    returncode: int
    output: str    # stdout and stderr, interleaved as LAMMPS wrote them
    wall: float    # seconds, start to exit
    maxrss_kb: int    # peak resident set of the child's process tree, KiB


def run(command, cwd, env=None):
    """Run command, capturing its output, wall time and peak RSS.

    The peak RSS comes from wait4() on this very child, so it is the child's own
    (the largest of the processes in its tree: .venv/bin/lmp is a Python wrapper
    that starts the real executable, and mpirun starts the ranks), never that of an
    earlier run as getrusage(RUSAGE_CHILDREN) would give.
    """
    command = [str(c) for c in command]
    start = time.perf_counter()
    with open(os.devnull, "rb") as devnull:
        proc = subprocess.Popen(command, cwd=cwd, env=env, stdin=devnull, stdout=subprocess.PIPE,
                                stderr=subprocess.STDOUT)
    chunks = []
    # read until EOF (the child closed its output), then reap it with wait4
    while True:
        chunk = proc.stdout.read1(1 << 16)
        if not chunk:
            break
        chunks.append(chunk)
    _, status, usage = os.wait4(proc.pid, 0)
    proc.returncode = os.waitstatus_to_exitcode(status)
    wall = time.perf_counter() - start
    proc.stdout.close()
    output = b"".join(chunks).decode(errors="replace")
    return Completed(command, proc.returncode, output, wall, int(usage.ru_maxrss))


def last_error(output):
    """The most telling line of a failed run's output."""
    lines = [line.strip() for line in output.splitlines() if line.strip()]
    errors = [line for line in lines if "ERROR" in line]
    return (errors or lines or ["no output"])[-1]


def add_pair_options_argument(parser, input_name, example="gradient normalised"):
    """--pair-options: more pair_style keywords for every sph/solid run, passed to the
    input `input_name` as its `options` variable (options_vars)."""
    parser.add_argument("--pair-options", default="",
                        help=f"more pair_style keywords for every sph/solid run, e.g. "
                        f"'{example}' ({input_name}'s `options` variable)")


def options_vars(options):
    """The -var arguments that hand pair_style keywords to an input (none: nothing)."""
    return ["-var", "options", options] if options else []


def plugin_snapshot(plugin_dir, dest_dir):
    """Copy the plugin to dest_dir, so that a rebuild during the sweep cannot change
    what is measured half-way; returns (directory to use, md5, mtime string)."""
    source = Path(plugin_dir) / PLUGIN_NAME
    if not source.exists():
        raise FileNotFoundError(f"no {PLUGIN_NAME} in {plugin_dir}: build it first "
                                "(cmake --build build)")
    dest_dir = Path(dest_dir)
    dest_dir.mkdir(parents=True, exist_ok=True)
    target = dest_dir / PLUGIN_NAME
    shutil.copy2(source, target)
    digest = hashlib.md5(target.read_bytes()).hexdigest()
    mtime = time.strftime("%Y-%m-%d %H:%M:%S", time.localtime(source.stat().st_mtime))
    return dest_dir, digest, mtime


def lammps_env(plugin_dir):
    env = dict(os.environ, LAMMPS_PLUGIN_PATH=str(Path(plugin_dir).resolve()))
    env["OMP_NUM_THREADS"] = "1"    # neither code is threaded here; keep it so
    return env


# ---------------------------------------------------------------- describing


def machine_info():
    """nproc, CPU model, memory, OS: what the numbers were measured on."""
    info = {"nproc": str(os.cpu_count())}
    model = "unknown"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    info["cpu"] = model
    try:
        for line in Path("/proc/meminfo").read_text().splitlines():
            if line.startswith("MemTotal"):
                info["memory"] = f"{int(line.split()[1]) / 2**20:.1f} GiB"
    except OSError:
        pass
    try:
        load = os.getloadavg()
        info["load"] = " ".join(f"{x:.2f}" for x in load)
    except OSError:
        pass
    info["os"] = platform.platform()
    return info


def git_state():
    """HEAD commit and whether the sources differ from it."""
    def git(*args):
        try:
            done = subprocess.run(["git", *args], cwd=REPO, capture_output=True, text=True,
                                  check=False)
            return done.stdout.strip()
        except OSError:
            return ""
    head = git("rev-parse", "--short", "HEAD") or "unknown"
    dirty = git("status", "--porcelain", "--", "src", "CMakeLists.txt")
    return head + (" (src/ modified)" if dirty else "")


def lammps_version(lmp):
    try:
        done = subprocess.run([str(lmp), "-h"], capture_output=True, text=True, check=False,
                              timeout=60)
    except (OSError, subprocess.TimeoutExpired):
        return "unknown"
    for line in done.stdout.splitlines():
        if "Large-scale Atomic/Molecular" in line:
            return line.split(" - ", 1)[1].strip() if " - " in line else line.strip()
    return "unknown"


# ---------------------------------------------------------------- LAMMPS output


LOOP_RE = re.compile(r"Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms")
MEM_RE = re.compile(r"Per MPI rank memory allocation \(min/avg/max\) = (\S+) \| (\S+) \| (\S+) Mbytes")
CPU_RE = re.compile(r"^(\S+)% CPU use with (\d+) MPI tasks")
SECTION_RE = re.compile(r"^(Pair|Bond|Kspace|Neigh|Comm|Output|Modify|Other)\s*\|(.*)$")
HIST_RE = re.compile(r"^(Nlocal|Nghost|Neighs|FullNghs):\s+(\S+) ave")


@dataclass
class RunStats:
    """What LAMMPS reports for one `run` command."""

    loop_time: float
    procs: int
    steps: int
    atoms: int
    sections: dict    # section -> average seconds
    sections_max: dict = field(default_factory=dict)    # section -> slowest rank's seconds
    nlocal: float = math.nan
    nghost: float = math.nan
    neighs: float = math.nan    # average pair-list entries per rank
    fullneighs: float = math.nan
    memory_mb: float = math.nan    # LAMMPS's own accounting, max over ranks
    cpu_pct: float = math.nan    # "% CPU use" of the loop (per rank; < 100 if it was preempted)

    @property
    def loop_cpu_time(self):
        """Loop time scaled by its CPU use: the time the loop would have taken had
        nothing else been running (a cross-check on a shared machine)."""
        return self.loop_time * self.cpu_pct / 100.0

    @property
    def particle_steps_per_s(self):
        return self.atoms * self.steps / self.loop_time if self.loop_time > 0 else math.nan

    @property
    def us_per_particle_step(self):
        return 1e6 * self.loop_time / (self.atoms * self.steps) if self.steps else math.nan

    @property
    def list_entries_per_atom(self):
        """Pair-list entries per owned atom, each pair once: Neighs of a half list, or half
        the FullNghs of a full one (sph/solid loop full: LAMMPS then prints Neighs 0)."""
        if not self.nlocal:
            return math.nan
        if not self.neighs and math.isfinite(self.fullneighs):
            return 0.5 * self.fullneighs / self.nlocal
        return self.neighs / self.nlocal


def parse_runs(output):
    """All `run` blocks of a LAMMPS output, in order."""
    stats = []
    memory = math.nan
    current = None
    for line in output.splitlines():
        m = MEM_RE.search(line)
        if m:
            memory = float(m.group(3))
            continue
        m = LOOP_RE.search(line)
        if m:
            current = RunStats(float(m.group(1)), int(m.group(2)), int(m.group(3)),
                               int(m.group(4)), {}, memory_mb=memory)
            stats.append(current)
            continue
        if current is None:
            continue
        m = CPU_RE.match(line.strip())
        if m:
            try:
                current.cpu_pct = float(m.group(1))
            except ValueError:
                pass
            continue
        m = SECTION_RE.match(line.strip())
        if m:
            fields = [f.strip() for f in m.group(2).split("|")]
            try:
                current.sections[m.group(1)] = float(fields[1] if len(fields) > 1 and fields[1]
                                                     else fields[0])
                if len(fields) > 2 and fields[2]:
                    current.sections_max[m.group(1)] = float(fields[2])
            except ValueError:
                pass
            continue
        m = HIST_RE.match(line.strip())
        if m:
            value = float(m.group(2))
            setattr(current, {"Nlocal": "nlocal", "Nghost": "nghost", "Neighs": "neighs",
                              "FullNghs": "fullneighs"}[m.group(1)], value)
    return stats


def parse_markers(output, prefix="BENCH"):
    """`print "BENCH key value"` lines of an input, as a dict of floats."""
    values = {}
    for line in output.splitlines():
        words = line.split()
        if len(words) == 3 and words[0] == prefix:
            try:
                values[words[1]] = float(words[2])
            except ValueError:
                pass
    return values


# ---------------------------------------------------------------- lattices


def lattice_neighbours(support, dim):
    """Lattice sites within the open ball of radius `support` (in spacings) around a
    site of the simple cubic (3d) or square (2d) lattice, the site itself excluded:
    the neighbour count of a particle in the bulk of an undeformed block."""
    reach = int(math.ceil(support))
    limit = support * support
    count = 0
    for offset in itertools.product(range(-reach, reach + 1), repeat=dim):
        r2 = sum(k * k for k in offset)
        if 0 < r2 < limit * (1.0 - 1e-12):
            count += 1
    return count


# ---------------------------------------------------------------- tables


def fmt(value, digits=2):
    if value is None:
        return "-"
    if isinstance(value, str):
        return value
    if not math.isfinite(value):
        return "nan"
    return f"{value:.{digits}f}"


def fmt_sig(value, digits=3):
    """Significant digits, for quantities spanning decades."""
    if value is None or not math.isfinite(value):
        return "nan"
    if value == 0:
        return "0"
    return f"{value:.{digits}g}"


def markdown_table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(str(c).replace("|", "/") for c in row) + " |" for row in rows]
    return "\n".join(lines)


def text_table(header, rows):
    """The same table for the terminal, columns aligned."""
    cells = [list(map(str, header))] + [[str(c) for c in row] for row in rows]
    widths = [max(len(r[k]) for r in cells) for k in range(len(header))]
    out = []
    for n, r in enumerate(cells):
        out.append("  ".join(c.ljust(w) if (n == 0 or k == 0) else c.rjust(w)
                             for k, (c, w) in enumerate(zip(r, widths))))
        if n == 0:
            out.append("  ".join("-" * w for w in widths))
    return "\n".join(out)


# ---------------------------------------------------------------- dumps


def read_dump(path):
    """A single-snapshot text dump written with `modify time yes`: (time, box, columns),
    box a list of (lo, hi) per dimension and columns a dict name -> list of floats,
    by the names of the `ITEM: ATOMS` header."""
    lines = Path(path).read_text().splitlines()
    items = {line[5:].split()[0]: k for k, line in enumerate(lines) if line.startswith("ITEM:")}
    for required in ("TIME", "NUMBER", "BOX", "ATOMS"):
        if required not in items:
            raise ValueError(f"{path}: no 'ITEM: {required}' (is `modify time yes` set?)")
    time_value = float(lines[items["TIME"] + 1])
    n_atoms = int(lines[items["NUMBER"] + 1])
    box = [tuple(float(v) for v in lines[items["BOX"] + 1 + d].split()[:2]) for d in range(3)]
    names = lines[items["ATOMS"]].split()[2:]
    rows = [line.split() for line in lines[items["ATOMS"] + 1:items["ATOMS"] + 1 + n_atoms]]
    if len(rows) != n_atoms:
        raise ValueError(f"{path}: {len(rows)} atom lines, header says {n_atoms}")
    columns = {name: [float(row[k]) for row in rows] for k, name in enumerate(names)}
    return time_value, box, columns


def parse_thermo(output):
    """The thermo tables of a LAMMPS output: a list of (header, rows), rows as lists of
    floats (non-numeric cells, e.g. `nan` printed as `-nan`, become float('nan'))."""
    tables = []
    header = None
    for line in output.splitlines():
        words = line.split()
        if words and words[0] == "Step":
            header = words
            tables.append((header, []))
            continue
        if header is None:
            continue
        if len(words) != len(header) or not words[0].lstrip("-").isdigit():
            if line.startswith("Loop time"):
                header = None
            continue
        row = []
        for w in words:
            try:
                row.append(float(w))
            except ValueError:
                row.append(math.nan)
        tables[-1][1].append(row)
    return tables


# ---------------------------------------------------------------- doc sections


def section_markers(name):
    return f"<!-- BEGIN {name}: generated, do not edit -->", f"<!-- END {name} -->"


def splice_section(doc, name, text):
    """Put `text` into the markdown file `doc` between the markers of section `name`:
    replaces an earlier version of the section, or appends it.  Each benchmark script owns
    its sections, so rerunning one of them leaves the others' in place."""
    begin, end = section_markers(name)
    block = f"{begin}\n{text.rstrip()}\n{end}\n"
    doc = Path(doc)
    old = doc.read_text() if doc.exists() else ""
    start = old.find(begin)
    stop = old.find(end, start) if start >= 0 else -1
    if start >= 0 and stop >= 0:
        rest = old[stop + len(end):].lstrip("\n")
        new = old[:start] + block + ("\n" + rest if rest else "")
    else:
        new = old.rstrip("\n") + ("\n\n" if old else "") + block
    doc.parent.mkdir(parents=True, exist_ok=True)
    doc.write_text(new)


def generated_sections(doc):
    """All marked sections of `doc` (markers included), in order, so that a script that
    rewrites the whole file can keep the sections other scripts wrote."""
    doc = Path(doc)
    if not doc.exists():
        return []
    text = doc.read_text()
    found = []
    for m in re.finditer(r"<!-- BEGIN (\S+): generated, do not edit -->", text):
        end = section_markers(m.group(1))[1]
        stop = text.find(end, m.end())
        if stop >= 0:
            found.append(text[m.start():stop + len(end)])
    return found


def run_pool(args, items, work, describe=None):
    """Run work(env, item) for every item, args.jobs at a time, with a snapshot of the plugin
    (args.plugin_dir copied to args.outdir/plugin, so that a rebuild during the sweep does not
    mix two builds); print describe(item) after each one if given.  Returns (md5, mtime) of
    the snapshot.  Raises FileNotFoundError if there is no plugin."""
    args.outdir.mkdir(parents=True, exist_ok=True)
    plugin_dir, digest, mtime = plugin_snapshot(args.plugin_dir, args.outdir / "plugin")
    env = lammps_env(plugin_dir)

    def one(item):
        work(env, item)
        if describe is not None:
            print(describe(item), flush=True)

    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        list(pool.map(one, items))
    return digest, mtime

