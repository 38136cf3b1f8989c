"""Reference timing: one BDQ gradient step in PyTorch on the CPU, one thread.

The sizes of RoboDojo's bench_bdq: observation 100 (the simplified task's encoder features),
N branches of P sub-actions, shared trunk / advantage / value widths as given, batch 64. One step
samples a minibatch from a 10 000-transition buffer, runs the online and target networks on s'
(Double Q), the mean-over-branches target, the online network on s, the importance-weighted
mean-over-branches squared TD loss, backward with the trunk's gradient scaled by 1/(N + 1),
global gradient-norm clipping at 10 and one Adam step.
Usage: /usr/bin/python3 bdq_update_torch.py SECONDS N P SHARED BRANCH VALUE
   e.g. bdq_update_torch.py 3 3 33 64,64 32 32
Prints two lines: `torch_bdq_updates_per_s <wall rate>` and `torch_bdq_updates_per_cpu_s <rate per
process CPU second>` (on a shared machine the CPU rate is the comparable one). OpenBLAS is pinned to
one thread.
"""
import os
import sys
import time

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # before torch loads OpenBLAS
import torch  # noqa: E402
import torch.nn as nn  # noqa: E402

torch.set_num_threads(1)
torch.manual_seed(0)

seconds = float(sys.argv[1]) if len(sys.argv) > 1 else 3.0
N = int(sys.argv[2]) if len(sys.argv) > 2 else 3
P = int(sys.argv[3]) if len(sys.argv) > 3 else 33
widths = lambda text: [int(w) for w in text.split(",") if w]  # noqa: E731
SHARED = widths(sys.argv[4]) if len(sys.argv) > 4 else [64, 64]
BRANCH = widths(sys.argv[5]) if len(sys.argv) > 5 else [32]
VALUE = widths(sys.argv[6]) if len(sys.argv) > 6 else [32]
OBS, BATCH, BUFFER, GAMMA = 100, 64, 10000, 0.99


def mlp(inputs, hidden, outputs, activate_output=False):
    layers, width = [], inputs
    for h in hidden:
        layers += [nn.Linear(width, h), nn.ReLU()]
        width = h
    layers.append(nn.Linear(width, outputs))
    if activate_output:
        layers.append(nn.ReLU())
    return nn.Sequential(*layers)


class Branching(nn.Module):
    def __init__(self):
        super().__init__()
        self.trunk = mlp(OBS, SHARED[:-1], SHARED[-1], activate_output=True)
        self.value = mlp(SHARED[-1], VALUE, 1)
        self.branches = nn.ModuleList(mlp(SHARED[-1], BRANCH, P) for _ in range(N))

    def forward(self, x, scale_trunk_grad=False):
        h = self.trunk(x)
        if scale_trunk_grad:
            h.register_hook(lambda g: g / (N + 1))
        v = self.value(h)
        return torch.stack([v + a - a.mean(1, keepdim=True) for a in (b(h) for b in self.branches)], 1)


online, target = Branching(), Branching()
target.load_state_dict(online.state_dict())
optimizer = torch.optim.Adam(online.parameters(), lr=1e-4)

obs_buf = torch.randn(BUFFER, OBS)
next_buf = torch.randn(BUFFER, OBS)
act_buf = torch.randint(0, P, (BUFFER, N))
rew_buf = torch.randn(BUFFER)
done_buf = torch.zeros(BUFFER)


def update():
    idx = torch.randint(0, BUFFER, (BATCH,))
    obs, nxt, act, rew, done = obs_buf[idx], next_buf[idx], act_buf[idx], rew_buf[idx], done_buf[idx]
    weights = torch.ones(BATCH)
    with torch.no_grad():
        best = online(nxt).argmax(2, keepdim=True)  # (B, N, 1)
        next_q = target(nxt).gather(2, best).squeeze(2).mean(1)
        y = rew + GAMMA * (1 - done) * next_q
    q = online(obs, scale_trunk_grad=True).gather(2, act.unsqueeze(2)).squeeze(2)  # (B, N)
    td = q - y.unsqueeze(1)
    loss = (weights * (td ** 2).mean(1)).mean()
    optimizer.zero_grad()
    loss.backward()
    torch.nn.utils.clip_grad_norm_(online.parameters(), 10.0)
    optimizer.step()
    return td.abs().mean(1).detach()  # the new priorities


for _ in range(50):
    update()
count, start, cpu_start = 0, time.perf_counter(), time.process_time()
while time.perf_counter() - start < seconds:
    update()
    count += 1
print(f"torch_bdq_updates_per_s {count / (time.perf_counter() - start):.2f}")
print(f"torch_bdq_updates_per_cpu_s {count / max(1e-9, time.process_time() - cpu_start):.2f}")
