#!/usr/bin/python3
"""RoboDojo's sweep worker on Optuna (Debian's python3-optuna).

`robodojo sweep` and `robodojo study --storage` validate their files in C++, write a JSON spec and
drive this program:

  sweep_worker.py create SPEC          create the storage's schema and the study, once, serialized
  sweep_worker.py work SPEC --worker K run trials until the budget is spent (Optuna's storage is the queue)
  sweep_worker.py status SPEC [--json FILE]   print trials, states and the best; FILE: for the studio

Every trial is an ordinary `robodojo train` run folder, started as a child process; its eval.csv
rows are reported as intermediate values for the pruner. A worker keeps its trial's heartbeat;
a trial whose worker died (kill -9) is marked FAIL by Optuna and re-queued by
RetryFailedTrialCallback, and the retry continues from the dead trial's newest checkpoint.
Exit codes: 0 done, 1 internal error, 2 bad input (unreachable database, a different study of the
same name), 128 + signal when stopped.
"""

import argparse
import contextlib
import csv
import ctypes
import fcntl
import hashlib
import json
import math
import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import time
import warnings

import optuna
import sqlalchemy
from optuna.storages import RDBStorage, RetryFailedTrialCallback, fail_stale_trials
from optuna.trial import TrialState

EXIT_BAD_INPUT = 2
# Heartbeat every 2 s; a trial silent for 10 s belongs to a dead worker.
HEARTBEAT_INTERVAL = 2
GRACE_PERIOD = 10
# How long a worker keeps retrying a lost database before giving up.
DATABASE_PATIENCE = 600.0
# The advisory-lock key that serializes schema creation and asking on PostgreSQL.
PG_LOCK_KEY = 7_160_316
DATABASE_ERRORS = (sqlalchemy.exc.OperationalError, sqlalchemy.exc.InterfaceError,
                   optuna.exceptions.StorageInternalError)


class BadInput(Exception):
    """Bad input: printed as one line, exit code 2."""


# ---------------------------------------------------------------------------------------------
# Messages and the stop flag

WHO = "robodojo sweep"
STOP_SIGNAL = 0


def say(text):
    print(f"{WHO}: {text}", flush=True)


def on_stop(signum, _frame):
    global STOP_SIGNAL
    STOP_SIGNAL = signum


def masked(url):
    """The URL without its password, for messages."""
    return re.sub(r"://([^:/@]+):[^@]*@", r"://\1:***@", url)


def first_line(error):
    # Optuna wraps the driver's error; the cause says what happened ("connection refused").
    while isinstance(error, optuna.exceptions.StorageInternalError) and (error.__cause__ or error.__context__):
        error = error.__cause__ or error.__context__
    text = str(getattr(error, "orig", None) or error).strip()
    return text.splitlines()[0] if text else type(error).__name__


# ---------------------------------------------------------------------------------------------
# Storage: the URL check, the serialized creation, the back-off on a lost database

def check_url(url):
    if not (url.startswith("sqlite:///") or url.startswith("postgresql://")
            or url.startswith("postgresql+psycopg2://")):
        raise BadInput(f"--storage: unsupported URL '{masked(url)}'; expected sqlite:///FILE or "
                       "postgresql://user@host[:port]/database")


def make_storage(url, max_retries):
    """Optuna's RDB storage with heartbeat and retry of trials whose worker died."""
    engine = {"connect_args": {"timeout": 60}} if url.startswith("sqlite") else {"pool_pre_ping": True}
    return RDBStorage(url, engine_kwargs=engine, heartbeat_interval=HEARTBEAT_INTERVAL,
                      grace_period=GRACE_PERIOD,
                      failed_trial_callback=RetryFailedTrialCallback(max_retry=max_retries))


@contextlib.contextmanager
def serialized(url):
    """One process at a time, across machines: a PostgreSQL advisory lock, or a lock file next to
    the SQLite database (which lives on this machine)."""
    if url.startswith("sqlite"):
        path = url[len("sqlite:///"):] + ".lock"
        with open(path, "a+") as handle:
            fcntl.flock(handle, fcntl.LOCK_EX)
            try:
                yield
            finally:
                fcntl.flock(handle, fcntl.LOCK_UN)
        return
    engine = sqlalchemy.create_engine(url, poolclass=sqlalchemy.pool.NullPool)
    with engine.connect() as connection:
        connection.execute(sqlalchemy.text(f"SELECT pg_advisory_lock({PG_LOCK_KEY})"))
        try:
            yield
        finally:
            connection.execute(sqlalchemy.text(f"SELECT pg_advisory_unlock({PG_LOCK_KEY})"))
    engine.dispose()


def retrying(what, function, *args, **kwargs):
    """Calls function, waiting with exponential back-off while the database is unreachable."""
    delay, deadline = 1.0, time.time() + DATABASE_PATIENCE
    while True:
        try:
            return function(*args, **kwargs)
        except DATABASE_ERRORS as error:
            if time.time() > deadline:
                raise
            say(f"lost the database while {what} ({first_line(error)}); retrying in {delay:.0f} s")
            time.sleep(delay)
            delay = min(delay * 2.0, 30.0)


# ---------------------------------------------------------------------------------------------
# The spec and the study

def read_spec(path):
    with open(path, encoding="utf-8") as handle:
        return json.load(handle)


def spec_hash(spec):
    """What makes trials comparable: the space, the objective and the base config, not the budget."""
    keys = ["kind", "space", "direction", "objective_source", "objective_column", "intermediate_column",
            "base_config_text", "runs"]
    return hashlib.sha256(json.dumps({k: spec.get(k) for k in keys}, sort_keys=True).encode()).hexdigest()


def study_name(spec):
    return ("study:" if spec.get("kind") == "study" else "sweep:") + spec["name"]


def create(spec):
    """Creates the schema and the study once (serialized across processes and machines); a study of
    the same name must be the same sweep. A failure leaves no half-created study behind."""
    url = spec["storage"]
    check_url(url)
    try:
        with serialized(url):
            storage = make_storage(url, spec.get("max_retries", 3))
            name, digest = study_name(spec), spec_hash(spec)
            existing = [s for s in optuna.get_all_study_summaries(storage, include_best_trial=False)
                        if s.study_name == name]
            if existing:
                stored = existing[0].user_attrs.get("spec_hash")
                if stored != digest:
                    raise BadInput(f"{spec.get('sweep_file', name)}: a different {spec.get('kind', 'sweep')} named "
                                   f"'{spec['name']}' is already in {masked(url)} (search space, objective or base "
                                   "config changed); give it another name")
                return "continuing"
            study = optuna.create_study(storage=storage, study_name=name, direction=spec.get("direction", "maximize"))
            try:
                for i, run in enumerate(spec.get("runs", [])):
                    study.enqueue_trial({"run": i}, user_attrs={"run_dir": run["folder"]})
                study.set_user_attr("spec", {k: v for k, v in spec.items() if k not in ("runs",)})
                study.set_user_attr("spec_hash", digest)
            except BaseException:
                optuna.delete_study(study_name=name, storage=storage)
                raise
            return "created"
    except DATABASE_ERRORS as error:
        raise BadInput(f"--storage: cannot use the database {masked(url)}: {first_line(error)}") from error
    except sqlalchemy.exc.ArgumentError as error:
        raise BadInput(f"--storage: invalid URL '{masked(url)}': {first_line(error)}") from error


def grid_space(spec):
    space = {}
    for p in spec["space"]:
        if p["type"] == "categorical":
            space[p["key"]] = p["choices"]
        else:
            step = p["step"] or 1
            count = int(math.floor((p["high"] - p["low"]) / step + 1e-9)) + 1
            values = [p["low"] + i * step for i in range(count)]
            space[p["key"]] = [int(round(v)) for v in values] if p["type"] == "int" else values
    return space


def make_sampler(spec, worker):
    seed = spec.get("sampler_seed", 0) + 1000 * worker
    name = spec.get("sampler", "tpe")
    if spec.get("kind") == "study" or name == "random":
        return optuna.samplers.RandomSampler(seed=seed)
    if name == "grid":
        return optuna.samplers.GridSampler(grid_space(spec), seed=seed)
    return optuna.samplers.TPESampler(seed=seed, n_startup_trials=spec.get("startup_trials", 10),
                                      constant_liar=True)


def make_pruner(spec):
    name = spec.get("pruner", "median")
    if spec.get("kind") == "study" or name == "none":
        return optuna.pruners.NopPruner()
    warmup = int(spec.get("pruner_warmup_steps", 0))
    if name == "successive_halving":
        return optuna.pruners.SuccessiveHalvingPruner(min_resource=warmup if warmup > 0 else "auto")
    return optuna.pruners.MedianPruner(n_startup_trials=spec.get("pruner_startup_trials", 5), n_warmup_steps=warmup)


def budget(spec):
    if spec.get("kind") == "study":
        return len(spec["runs"])
    trials = int(spec["trials"])
    if spec.get("sampler") == "grid":
        trials = min(trials, math.prod(len(v) for v in grid_space(spec).values()))
    return trials


# ---------------------------------------------------------------------------------------------
# One trial: sample, start `robodojo train`, report evaluations, prune, tell

def suggest(trial, spec):
    """The trial's values as --set text, in space order; conditional parameters only when their
    parent took one of the listed choices. A study's trial carries its run index instead."""
    if spec.get("kind") == "study":
        return {"run": str(trial.suggest_int("run", 0, len(spec["runs"]) - 1))}
    values = {}
    for p in spec["space"]:
        if p.get("when_key") and values.get(p["when_key"]) not in p["when_values"]:
            continue
        if p["type"] == "categorical":
            values[p["key"]] = trial.suggest_categorical(p["key"], p["choices"])
        elif p["type"] == "int":
            values[p["key"]] = str(trial.suggest_int(p["key"], int(p["low"]), int(p["high"]),
                                                     step=int(p["step"] or 1), log=p["log"]))
        else:
            values[p["key"]] = repr(trial.suggest_float(p["key"], p["low"], p["high"], log=p["log"],
                                                        step=p["step"] or None))
    return values


def die_with_parent():
    """In the child: SIGKILL when this worker dies, so a killed worker leaves no orphan training."""
    ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG


def has_checkpoint(folder):
    checkpoints = os.path.join(folder, "checkpoints")
    return os.path.isdir(checkpoints) and any(n.startswith("step_") and n.endswith(".ckpt")
                                              for n in os.listdir(checkpoints))


def read_csv_column(path, column):
    """(step, value) of every row of a CSV file with a finite value in `column`."""
    rows = []
    try:
        with open(path, newline="", encoding="utf-8") as handle:
            for row in csv.DictReader(handle):
                try:
                    value = float(row.get(column, ""))
                    if math.isfinite(value):
                        rows.append((int(float(row.get("step", len(rows)))), value))
                except ValueError:
                    pass
    except FileNotFoundError:
        pass
    return rows


def objective_value(spec, folder):
    """The objective of a finished run folder, as core::readRunMetric reads it."""
    source, column = spec["objective_source"], spec["objective_column"]
    if source == "summary":
        try:
            with open(os.path.join(folder, "summary.json"), encoding="utf-8") as handle:
                value = json.load(handle)
            for part in column.split("."):
                value = value[part]
            return float(value)
        except (OSError, KeyError, TypeError, ValueError):
            return None
    log = "eval.csv" if source.startswith("eval") else "metrics.csv"
    values = [v for _, v in read_csv_column(os.path.join(folder, log), column)]
    if not values:
        return None
    return {"eval_best": max, "eval_last": lambda v: v[-1], "metrics_final": lambda v: v[-1],
            "metrics_sum": sum, "metrics_mean": lambda v: sum(v) / len(v)}[source](values)


class TrialRunner:
    """Runs one asked trial to its end and tells Optuna how it ended."""

    def __init__(self, spec, study, storage, worker):
        self.spec, self.study, self.storage, self.worker = spec, study, storage, worker

    def command(self, trial, values, folder):
        """`robodojo train` for the trial: a retry resumes from the dead trial's newest checkpoint."""
        exe = self.spec["robodojo"]
        history = trial.system_attrs.get("retry_history", [])
        if self.spec.get("kind") == "study":
            run = self.spec["runs"][int(values["run"])]
            if has_checkpoint(folder):
                return [exe, "train", "--resume", folder], "resumed from its checkpoint"
            shutil.rmtree(folder, ignore_errors=True)
            os.makedirs(os.path.dirname(folder), exist_ok=True)
            return [exe, "train", run["config"], "--out", folder], ""
        if history:
            previous = os.path.join(self.spec["sweep_dir"], "trials", f"{history[-1]:04d}")
            if has_checkpoint(previous):
                shutil.rmtree(folder, ignore_errors=True)
                shutil.copytree(previous, folder)
                with contextlib.suppress(FileNotFoundError):
                    os.remove(os.path.join(folder, "run.lock"))
                return [exe, "train", "--resume", folder], f"retry of trial {history[-1]}, from its checkpoint"
            note = f"retry of trial {history[-1]}, from the start (it left no checkpoint)"
        else:
            note = ""
        shutil.rmtree(folder, ignore_errors=True)
        sets = [a for key, text in values.items() for a in ("--set", f"{key}={text}")]
        return [exe, "train", self.spec["base_config"], *sets, "--out", folder], note

    def run(self, trial):
        values = suggest(trial, self.spec)
        if self.spec.get("kind") == "study":
            folder = os.path.join(self.spec["study_dir"], self.spec["runs"][int(values["run"])]["folder"])
        else:
            folder = os.path.join(self.spec["sweep_dir"], "trials", f"{trial.number:04d}")
        retrying("recording the trial", trial.set_user_attr, "run_dir", folder)
        retrying("recording the trial", trial.set_user_attr, "worker", f"{socket.gethostname()}:{os.getpid()}")
        command, note = self.command(trial, values, folder)
        label = f"run {values['run']}" if "run" in values else ", ".join(f"{k}={v}" for k, v in values.items())
        say(f"worker {self.worker}: trial {trial.number} ({label}){' — ' + note if note else ''}")

        logs = os.path.join(self.spec.get("sweep_dir") or self.spec["study_dir"], "logs")
        os.makedirs(logs, exist_ok=True)
        with open(os.path.join(logs, f"trial_{trial.number:04d}.log"), "ab") as log:
            child = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT, preexec_fn=die_with_parent)
            ended = self.watch(trial, child, folder)
        self.finish(trial, child, folder, ended)

    def watch(self, trial, child, folder):
        """Keeps the heartbeat, reports new evaluations and prunes, until the child ends."""
        reported, last_beat, ended = set(), 0.0, None
        eval_csv = os.path.join(folder, "eval.csv")
        while True:
            running = child.poll() is None
            if time.time() - last_beat >= HEARTBEAT_INTERVAL / 2:
                retrying("keeping the heartbeat", self.storage.record_heartbeat, trial._trial_id)
                last_beat = time.time()
            # A study's runs are not pruned, so only a sweep's trials report their evaluations.
            evaluations = [] if self.spec.get("kind") == "study" else \
                read_csv_column(eval_csv, self.spec["intermediate_column"])
            for step, value in evaluations:
                if step in reported:
                    continue
                reported.add(step)
                retrying("reporting an evaluation", trial.report, value, step)
                if running and ended is None and retrying("asking the pruner", trial.should_prune):
                    ended = "pruned"
                    child.terminate()
            if STOP_SIGNAL and ended is None and running:
                ended = "stopped"
                child.send_signal(signal.SIGTERM)
            if not running:
                return ended
            time.sleep(0.25)

    def finish(self, trial, child, folder, ended):
        code = child.returncode
        if ended == "pruned":
            self.tell(trial, TrialState.PRUNED, None, "pruned")
        elif ended == "stopped" or (STOP_SIGNAL and code != 0):
            # Stopped with the sweep: fail it and queue it again; continuing the sweep resumes it.
            self.tell(trial, TrialState.FAIL, None, "stopped (queued again)")
            frozen = retrying("re-queuing the trial", self.storage.get_trial, trial._trial_id)
            retrying("re-queuing the trial", RetryFailedTrialCallback(max_retry=None), self.study, frozen)
        elif code != 0:
            retrying("recording the trial", trial.set_user_attr, "error", f"robodojo train exited with {code}")
            self.tell(trial, TrialState.FAIL, None, f"failed: robodojo train exited with {code}")
        elif self.spec.get("kind") == "study":
            self.tell(trial, TrialState.COMPLETE, float(trial.params["run"]), "finished")
        else:
            value = objective_value(self.spec, folder)
            if value is None:
                self.tell(trial, TrialState.FAIL, None, f"failed: no {self.spec['objective_column']} in the run")
            else:
                self.tell(trial, TrialState.COMPLETE, value, f"value {value:.6g}")

    def tell(self, trial, state, value, text):
        def once():
            # A tell that reached the database before the connection dropped is not repeated.
            if self.storage.get_trial(trial._trial_id).state.is_finished():
                return
            self.study.tell(trial, value if state == TrialState.COMPLETE else None, state=state)
        retrying("telling the result", once)
        say(f"worker {self.worker}: trial {trial.number} {text}")


# ---------------------------------------------------------------------------------------------
# The worker loop

def counts(study):
    trials = study.get_trials(deepcopy=False)
    by = {s: sum(1 for t in trials if t.state == s) for s in TrialState}
    return by[TrialState.COMPLETE] + by[TrialState.PRUNED], by[TrialState.RUNNING], by[TrialState.WAITING]


def next_trial(study, spec):
    """Under the lock: a queued trial (a retry, a study's run) first, else a new one while the
    budget allows. None: nothing to do now; "done": the budget is spent."""
    with serialized(spec["storage"]):
        fail_stale_trials(study)
        done, running, waiting = counts(study)
        if waiting == 0:
            if spec.get("kind") == "study":
                return "done" if running == 0 else None
            if done >= budget(spec):
                return "done"
            if done + running >= budget(spec):
                return None
        trial = study.ask()
        study._storage.record_heartbeat(trial._trial_id)
        return trial


def work(spec, worker):
    storage = retrying("connecting", make_storage, spec["storage"], spec.get("max_retries", 3))
    study = retrying("loading the study", optuna.load_study, study_name=study_name(spec), storage=storage,
                     sampler=make_sampler(spec, worker), pruner=make_pruner(spec))
    runner = TrialRunner(spec, study, storage, worker)
    started, timeout = time.time(), float(spec.get("timeout") or 0)
    while not STOP_SIGNAL:
        if timeout > 0 and time.time() - started >= timeout:
            say(f"worker {worker}: time budget of {timeout:g} s spent")
            break
        trial = retrying("asking for a trial", next_trial, study, spec)
        if trial == "done":
            break
        if trial is None:
            time.sleep(HEARTBEAT_INTERVAL)  # others still run the last trials; one may need a retry
            continue
        runner.run(trial)
    return 128 + STOP_SIGNAL if STOP_SIGNAL else 0


# ---------------------------------------------------------------------------------------------
# Status: the table, the best trial, and the studio's JSON

def trial_record(trial):
    duration = (trial.datetime_complete - trial.datetime_start).total_seconds() \
        if trial.datetime_complete and trial.datetime_start else None
    history = trial.system_attrs.get("retry_history", [])
    return {"number": trial.number, "state": trial.state.name, "value": trial.value,
            "params": {k: (v if isinstance(v, (int, float, str)) else str(v)) for k, v in trial.params.items()},
            "duration": duration, "run_dir": trial.user_attrs.get("run_dir", ""),
            "retry_of": history[-1] if history else None,
            "intermediate": sorted([int(s), v] for s, v in trial.intermediate_values.items())}


def importances(study):
    """Optuna's parameter importances (fANOVA) over the completed trials; {} until there are enough."""
    completed = [t for t in study.get_trials(deepcopy=False) if t.state == TrialState.COMPLETE]
    if len(completed) < 3:
        return {}
    try:
        return {k: float(v) for k, v in optuna.importance.get_param_importances(study).items()}
    except (ImportError, ValueError, RuntimeError, ZeroDivisionError):
        return {}  # fANOVA needs scikit-learn (python3-sklearn) and a search space shared by the trials


def status(spec, json_path):
    url = spec["storage"]
    check_url(url)
    try:
        storage = RDBStorage(url, engine_kwargs={"connect_args": {"timeout": 60}} if url.startswith("sqlite") else {})
        study = optuna.load_study(study_name=study_name(spec), storage=storage)
    except KeyError as error:
        raise BadInput(f"no {spec.get('kind', 'sweep')} named '{spec['name']}' in {masked(url)} yet") from error
    except DATABASE_ERRORS as error:
        raise BadInput(f"--storage: cannot use the database {masked(url)}: {first_line(error)}") from error
    trials = [trial_record(t) for t in study.get_trials(deepcopy=False)]
    complete = [t for t in trials if t["state"] == "COMPLETE"]
    best = None
    if complete:
        best = (max if spec.get("direction", "maximize") == "maximize" else min)(complete, key=lambda t: t["value"])
    if json_path:
        record = {"name": spec["name"], "kind": spec.get("kind", "sweep"), "direction": spec.get("direction"),
                  "storage": masked(url), "objective": f"{spec.get('objective_source')} {spec.get('objective_column')}",
                  "budget": budget(spec), "trials": trials, "best": best["number"] if best else None,
                  "importances": importances(study), "written": time.time()}
        temporary = json_path + ".tmp"
        with open(temporary, "w", encoding="utf-8") as handle:
            json.dump(record, handle)
        os.replace(temporary, json_path)
        return 0
    states = {}
    for t in trials:
        states[t["state"]] = states.get(t["state"], 0) + 1
    print(f"{spec.get('kind', 'sweep')} {spec['name']} in {masked(url)}: {len(trials)} trial(s)"
          + "".join(f", {n} {s.lower()}" for s, n in sorted(states.items())) + f"; budget {budget(spec)}")
    print(f"{'trial':>5}  {'state':<8}  {'value':>12}  {'duration':>9}  params")
    for t in trials:
        value = "" if t["value"] is None else f"{t['value']:.6g}"
        duration = "" if t["duration"] is None else f"{t['duration']:.1f} s"
        retry = f" (retry of {t['retry_of']})" if t["retry_of"] is not None else ""
        params = ", ".join(f"{k}={v}" for k, v in t["params"].items())
        print(f"{t['number']:>5}  {t['state']:<8}  {value:>12}  {duration:>9}  {params}{retry}")
    if best:
        params = ", ".join(f"{k}={v}" for k, v in best["params"].items())
        print(f"best so far: trial {best['number']}, value {best['value']:.6g} ({params}) in {best['run_dir']}")
    return 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("command", choices=["create", "work", "status"])
    parser.add_argument("spec", help="the JSON spec written by robodojo sweep / robodojo study")
    parser.add_argument("--worker", type=int, default=0, help="worker number (messages, sampler seed)")
    parser.add_argument("--json", default="", help="status: write the studio's JSON here instead of printing")
    args = parser.parse_args()
    global WHO
    spec = read_spec(args.spec)
    WHO = "robodojo " + spec.get("kind", "sweep")
    signal.signal(signal.SIGINT, on_stop)
    signal.signal(signal.SIGTERM, on_stop)
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    # Optuna 3.1's notes about experimental and deprecated APIs used on purpose here, and its advice
    # to use heartbeats with Study.optimize (this loop keeps the heartbeat itself).
    warnings.filterwarnings("ignore", category=optuna.exceptions.ExperimentalWarning)
    warnings.filterwarnings("ignore", message="system_attrs has been deprecated")
    warnings.filterwarnings("ignore", message="Heartbeat of storage is supposed")
    try:
        if args.command == "create":
            say(f"{create(spec)} {spec.get('kind', 'sweep')} '{spec['name']}' in {masked(spec['storage'])}")
            return 0
        if args.command == "status":
            return status(spec, args.json)
        return work(spec, args.worker)
    except BadInput as error:
        print(f"{WHO}: {error}", file=sys.stderr, flush=True)
        return EXIT_BAD_INPUT


if __name__ == "__main__":
    sys.exit(main())
