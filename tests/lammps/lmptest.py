"""Helpers for the LAMMPS-level tests: run build/lmp on an input and read what it wrote.

The expected values in the tests are computed here in Python from the paper's formulas, independently of
the plugin's code; these helpers only run LAMMPS and parse its files."""

import os
import re
import subprocess
import tempfile
import unittest

LMP = os.environ.get("FCM_LMP", "")
# mpirun as root and with more ranks than cores (the tests run 3 ranks on 2-core machines)
for _key in ("OMPI_ALLOW_RUN_AS_ROOT", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "OMPI_MCA_rmaps_base_oversubscribe"):
    os.environ.setdefault(_key, "1")


class LammpsRun:
    def __init__(self, workdir, returncode, log):
        self.workdir = workdir
        self.returncode = returncode
        self.log = log

    def path(self, name):
        return os.path.join(self.workdir, name)

    def thermo_tables(self):
        """Every thermo table of the log, each a list of rows (dicts: column name -> float)."""
        tables, header = [], None
        for line in self.log.splitlines():
            words = line.split()
            if words and words[0] == "Step":
                header = words
                tables.append([])
            elif header and words[:2] == ["Loop", "time"]:
                header = None
            elif header and len(words) == len(header):
                try:
                    tables[-1].append({k: float(v) for k, v in zip(header, words)})
                except ValueError:
                    header = None
        return tables

    def thermo(self):
        """Rows of the last thermo table."""
        tables = self.thermo_tables()
        return tables[-1] if tables else []


def run_lmp(script, nprocs=1, files=None, check=True, workdir=None, env=None):
    """Run the input text `script` in a fresh folder (or `workdir`); `files` maps names to contents;
    `env` maps environment variables to values, None to remove them (OMP_NUM_THREADS: threads per rank)."""
    if not LMP:
        raise unittest.SkipTest("FCM_LMP is not set: run through ctest --test-dir build")
    workdir = workdir or tempfile.mkdtemp(prefix="fcmtest-")
    for name, text in (files or {}).items():
        with open(os.path.join(workdir, name), "w") as fh:
            fh.write(text)
    with open(os.path.join(workdir, "in.test"), "w") as fh:
        fh.write(script)
    cmd = [LMP, "-nocite", "-echo", "log", "-in", "in.test", "-log", "log.lammps", "-screen", "none"]
    environment = dict(os.environ)
    for key, value in (env or {}).items():
        if value is None:
            environment.pop(key, None)
        else:
            environment[key] = str(value)
    if nprocs > 1:
        cmd = ["mpirun", "-np", str(nprocs)] + cmd
    proc = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True, timeout=240, env=environment)
    log_path = os.path.join(workdir, "log.lammps")
    log = ""
    if os.path.exists(log_path):
        with open(log_path) as fh:
            log = fh.read()
    log += proc.stdout + proc.stderr
    run = LammpsRun(workdir, proc.returncode, log)
    if check and proc.returncode != 0:
        raise AssertionError(f"lmp failed with {proc.returncode} in {workdir}:\n{log[-3000:]}")
    return run


def read_dump(path):
    """Last snapshot of a LAMMPS text dump (custom or local): list of dicts keyed by column name."""
    with open(path) as fh:
        text = fh.read()
    snapshots = text.split("ITEM: TIMESTEP")
    last = snapshots[-1].splitlines()
    for k, line in enumerate(last):
        if line.startswith("ITEM: ATOMS") or line.startswith("ITEM: ENTRIES"):
            cols = line.split()[2:]
            return [dict(zip(cols, map(float, row.split()))) for row in last[k + 1:] if row.strip()]
    return []


def error_message(log):
    """The ERROR line LAMMPS printed, or ''."""
    m = re.search(r"^ERROR.*$", log, re.M)
    return m.group(0) if m else ""
