#!/usr/bin/env python3
"""Assembles the working seed corpus and dictionary of every fuzz target (tests/fuzz/README.md).

    python3 tests/fuzz/make_corpus.py --robodojo build-fuzz/app/robodojo --out build-fuzz

For each target: OUT/corpus/<target>/ gets the committed seeds (tests/fuzz/corpus/<target>/), the
shipped files of its kind (resources/..., tests/testdata/bad/...) and, for the binary kinds, files
made here by robodojo itself (two tiny runs: a checkpoint, replays, JSON and ONNX models), turned
into the target's input form; OUT/dict/<target>.dict gets YAML or XML syntax tokens, the keys found
in the seeds and, for run files, every parameter key and id `robodojo list` prints. libFuzzer adds
what it finds to OUT/corpus/<target>/, so a later run starts from there.
"""

import argparse
import glob
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

# Shipped files per target (globs relative to the checkout).
SHIPPED = {
    "run_config": ["resources/configs/*/[!m]*.yaml", "tests/testdata/bad/*.yaml"],
    "scene_file": ["resources/scenes/*.yaml", "tests/testdata/bad/scene_file_*.yaml"],
    "urdf": ["resources/robots/*.urdf", "tests/testdata/bad/urdf_*.urdf"],
    "maze": ["resources/mazes/*.txt"],
    "study": ["resources/studies/*.yaml", "tests/testdata/bad/study_*.yaml"],
    "sweep": ["resources/sweeps/*.yaml"],
    "mlagents": ["resources/configs/*/mlagents_*.yaml", "tests/testdata/bad/mlagents_*.yaml"],
    "checkpoint": [],
    "replay": [],
    "model_json": [],
    "model_onnx": [],
}
# The YAML targets (the others are XML, plain text or binary).
YAML_TARGETS = {"run_config", "scene_file", "study", "sweep", "mlagents"}
# Targets whose files name scenes, algorithms and parameters.
PARAM_TARGETS = {"run_config", "study", "sweep", "mlagents"}
CONTAINER_HEADER = 8 + 4 + 8 + 8  # magic, version, payload size, checksum


def copy_seeds(target, corpus):
    """The committed seeds and the shipped files of the target's kind."""
    count = 0
    for path in sorted(glob.glob(os.path.join(ROOT, "tests/fuzz/corpus", target, "*"))):
        shutil.copy(path, corpus)
        count += 1
    for pattern in SHIPPED[target]:
        for path in sorted(glob.glob(os.path.join(ROOT, pattern))):
            shutil.copy(path, os.path.join(corpus, os.path.basename(os.path.dirname(path)) + "_" + os.path.basename(path)))
            count += 1
    return count


def container_input(path):
    """A container file as the container targets take it: the u32 version, then the payload."""
    with open(path, "rb") as f:
        data = f.read()
    if len(data) < CONTAINER_HEADER:
        return None
    return data[8:12] + data[CONTAINER_HEADER:]


def replay_input(path):
    """A replay file as fuzz_replay takes it: the u32 version, then the decompressed payload."""
    data = container_input(path)
    if data is None:
        return None
    outer = data[4:]
    raw_size, frame_size = struct.unpack_from("<QQ", outer, 0)
    frame = outer[16:16 + frame_size]
    raw = subprocess.run(["zstd", "-d", "-c", "-q"], input=frame, stdout=subprocess.PIPE, check=True).stdout
    if len(raw) != raw_size:
        sys.exit("make_corpus: %s: decompressed %d bytes, expected %d" % (path, len(raw), raw_size))
    return data[:4] + raw


def write(path, data):
    with open(path, "wb") as f:
        f.write(data)


def generated_seeds(robodojo, out):
    """Two tiny runs (cartpole PPO, observation normalization on; pendulum SAC) and their exports."""
    made = {"checkpoint": [], "replay": [], "model_json": [], "model_onnx": []}
    runs = {
        "cartpole_ppo": ["--scene", "cartpole", "--algo", "ppo", "--steps", "256", "--set", "n_envs=2",
                         "--set", "algorithm.n_steps=32", "--set", "algorithm.net_arch_pi=[8]",
                         "--set", "algorithm.net_arch_vf=[8]", "--set", "normalize_observation=true"],
        "pendulum_sac": ["--scene", "pendulum", "--algo", "sac", "--steps", "256",
                         "--set", "algorithm.learning_starts=64", "--set", "algorithm.buffer_size=256",
                         "--set", "algorithm.net_arch=[8]"],
    }
    with tempfile.TemporaryDirectory(prefix="dojo-fuzz-seeds-") as work:
        for name, args in runs.items():
            run = os.path.join(work, name)
            common = ["--set", "checkpoint_every=256", "--set", "eval_every=256", "--set", "eval_episodes=1",
                      "--out", run]
            subprocess.run([robodojo, "train"] + args + common, check=True, stdout=subprocess.DEVNULL)
            for ckpt in sorted(glob.glob(os.path.join(run, "checkpoints", "*.ckpt"))):
                made["checkpoint"].append((name + "_" + os.path.basename(ckpt), container_input(ckpt)))
            for replay in sorted(glob.glob(os.path.join(run, "replays", "*.dreplay")))[:2]:
                made["replay"].append((name + "_" + os.path.basename(replay), replay_input(replay)))
            for fmt, target in (("json", "model_json"), ("onnx", "model_onnx")):
                model = os.path.join(work, name + "." + fmt)
                subprocess.run([robodojo, "export", run, "--format", fmt, "--out", model], check=True,
                               stdout=subprocess.DEVNULL)
                with open(model, "rb") as f:
                    made[target].append((name + "." + fmt, f.read()))
    # The shipped binary test files: an old replay version and the bad checkpoints and replays.
    made["replay"].append(("cartpole_v1.dreplay", replay_input(os.path.join(ROOT, "tests/testdata/replay/cartpole_v1.dreplay"))))
    for path in sorted(glob.glob(os.path.join(ROOT, "tests/testdata/bad/*.ckpt"))):
        made["checkpoint"].append(("bad_" + os.path.basename(path), container_input(path)))
    return made


def param_tokens(robodojo):
    """Scene and algorithm ids and every parameter key (qualified and bare) from robodojo list."""
    def lines(*args):
        return subprocess.run([robodojo, "list"] + list(args), check=True, stdout=subprocess.PIPE,
                              text=True).stdout.splitlines()[1:]
    scenes = [line.split()[0] for line in lines("scenes") if line.strip()]
    algos = [line.split()[0] for line in lines("algos") if line.strip()]
    tokens = set(scenes) | set(algos)
    for owner in scenes + algos + ["trainer"]:
        for line in lines("params", owner):
            if not line.strip():
                continue
            key = line.split()[0]
            tokens.add(key)
            tokens.add(key.split(".", 1)[-1])
    return tokens


def seed_tokens(corpus, target):
    """Keys (YAML, JSON) or element and attribute names (XML) that occur in the seeds."""
    tokens = set()
    for path in glob.glob(os.path.join(corpus, "*")):
        with open(path, "rb") as f:
            text = f.read().decode("utf-8", "replace")
        if target == "urdf":
            tokens |= {"<" + t for t in re.findall(r"<([A-Za-z_]+)", text)}
            tokens |= {t + "=" for t in re.findall(r"([A-Za-z_]+)=", text)}
        elif target == "model_json":
            tokens |= {'"%s":' % t for t in re.findall(r'"([A-Za-z_]+)"\s*:', text)}
        else:
            tokens |= {t + ":" for t in re.findall(r"^[\s-]*([A-Za-z_][A-Za-z0-9_.]*):", text, re.M)}
    return tokens


def write_dict(path, target, tokens):
    """libFuzzer's dictionary format: one quoted token per line."""
    with open(os.path.join(ROOT, "tests/fuzz/dict", ("yaml" if target in YAML_TARGETS else target) + ".dict")) as f:
        static = f.read()
    lines = []
    for token in sorted(tokens):
        if token and len(token) < 64 and all(32 <= ord(c) < 127 for c in token):
            lines.append('"%s"' % token.replace("\\", "\\\\").replace('"', '\\"'))
    write(path, (static + "\n".join(lines) + "\n").encode())


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robodojo", required=True, help="the robodojo binary that makes the binary seeds")
    parser.add_argument("--out", required=True, help="the fuzz build folder (corpus/ and dict/ go there)")
    args = parser.parse_args()
    robodojo = os.path.abspath(args.robodojo)
    os.makedirs(os.path.join(args.out, "dict"), exist_ok=True)

    generated = generated_seeds(robodojo, args.out)
    params = param_tokens(robodojo)
    for target in SHIPPED:
        corpus = os.path.join(args.out, "corpus", target)
        os.makedirs(corpus, exist_ok=True)
        count = copy_seeds(target, corpus)
        for name, data in generated.get(target, []):
            if data is not None:
                write(os.path.join(corpus, name), data)
                count += 1
        tokens = seed_tokens(corpus, target) if target in YAML_TARGETS | {"urdf", "model_json"} else set()
        if target in PARAM_TARGETS:
            tokens |= params
        dict_path = os.path.join(args.out, "dict", target + ".dict")
        if os.path.exists(os.path.join(ROOT, "tests/fuzz/dict", ("yaml" if target in YAML_TARGETS else target) + ".dict")):
            write_dict(dict_path, target, tokens)
        print("make_corpus: %-11s %3d seeds%s" % (target, count, ", dictionary" if os.path.exists(dict_path) else ""))


if __name__ == "__main__":
    main()
