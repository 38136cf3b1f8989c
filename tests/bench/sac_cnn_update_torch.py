"""Reference timing: one CNN-SAC update in PyTorch on the CPU, the same work as bench_cnn's SAC row.

Observation 2×64×64 (depth plus a width channel read at pixel [0, 0]), Nature CNN (32@8×8 s4,
64@4×4 s2, 64@3×3 s1, FC 512 ReLU) + width → 513 features; actor and twin critic heads [64, 64] ReLU;
action 4; batch 64. The actor has its own trunk, the critics share one (with a target copy); the
actor loss reads the critic trunk's features of s from the critic pass (no trunk gradient), as
RoboDojo's SAC does. One thread. Prints `torch_cnn_sac_ms_per_update <wall> cpu <cpu>`.
Run with Debian's interpreter: /usr/bin/python3 sac_cnn_update_torch.py [updates]
"""
import os
import sys
import time

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # before torch loads OpenBLAS
import torch  # noqa: E402
import torch.nn as nn  # noqa: E402

torch.set_num_threads(1)
torch.manual_seed(0)
SIDE, ACT, HIDDEN, BATCH, FEATURES = 64, 4, 64, 64, 512


class Trunk(nn.Module):
    """Nature CNN over channel 0, then the width value of channel 1 appended."""

    def __init__(self):
        super().__init__()
        self.conv = nn.Sequential(nn.Conv2d(1, 32, 8, 4), nn.ReLU(), nn.Conv2d(32, 64, 4, 2), nn.ReLU(),
                                  nn.Conv2d(64, 64, 3, 1), nn.ReLU(), nn.Flatten(),
                                  nn.Linear(64 * 4 * 4, FEATURES), nn.ReLU())

    def forward(self, obs):
        return torch.cat([self.conv(obs[:, :1]), obs[:, 1, 0, :1]], 1)


def head(inputs, outputs):
    return nn.Sequential(nn.Linear(inputs, HIDDEN), nn.ReLU(), nn.Linear(HIDDEN, HIDDEN), nn.ReLU(),
                         nn.Linear(HIDDEN, outputs))


actor_trunk, actor_head = Trunk(), head(FEATURES + 1, 2 * ACT)
critic_trunk, q1, q2 = Trunk(), head(FEATURES + 1 + ACT, 1), head(FEATURES + 1 + ACT, 1)
target_trunk, q1_target, q2_target = Trunk(), head(FEATURES + 1 + ACT, 1), head(FEATURES + 1 + ACT, 1)
for target, source in ((target_trunk, critic_trunk), (q1_target, q1), (q2_target, q2)):
    target.load_state_dict(source.state_dict())
log_alpha = torch.zeros(1, requires_grad=True)
actor_opt = torch.optim.Adam(list(actor_trunk.parameters()) + list(actor_head.parameters()), lr=3e-4)
critic_opt = torch.optim.Adam(list(critic_trunk.parameters()) + list(q1.parameters()) + list(q2.parameters()),
                              lr=3e-4)
alpha_opt = torch.optim.Adam([log_alpha], lr=3e-4)

obs = torch.rand(BATCH, 2, SIDE, SIDE)
next_obs = torch.rand(BATCH, 2, SIDE, SIDE)
act = torch.rand(BATCH, ACT) * 2 - 1
rew = torch.randn(BATCH, 1)


def sample(o):
    mean, log_std = actor_head(actor_trunk(o)).chunk(2, dim=-1)
    log_std = log_std.clamp(-20, 2)
    std = log_std.exp()
    u = mean + std * torch.randn_like(mean)
    a = torch.tanh(u)
    logp = (-0.5 * ((u - mean) / std) ** 2 - log_std - 0.9189385332).sum(-1, keepdim=True)
    return a, logp - torch.log(1 - a * a + 1e-6).sum(-1, keepdim=True)


def update():
    with torch.no_grad():
        na, nlogp = sample(next_obs)
        x = torch.cat([target_trunk(next_obs), na], 1)
        y = rew + 0.99 * (torch.min(q1_target(x), q2_target(x)) - log_alpha.exp() * nlogp)
    a, logp = sample(obs)
    alpha_loss = -(log_alpha * (logp - ACT).detach()).mean()
    alpha_opt.zero_grad()
    alpha_loss.backward(retain_graph=True)
    alpha_opt.step()
    alpha = log_alpha.exp().detach()
    features = critic_trunk(obs)
    x = torch.cat([features, act], 1)
    critic_loss = 0.5 * (((q1(x) - y) ** 2).mean() + ((q2(x) - y) ** 2).mean())
    critic_opt.zero_grad()
    critic_loss.backward()
    critic_opt.step()
    xa = torch.cat([features.detach(), a], 1)
    actor_loss = (alpha * logp - torch.min(q1(xa), q2(xa))).mean()
    actor_opt.zero_grad()
    actor_loss.backward()
    actor_opt.step()
    with torch.no_grad():
        for target, source in ((target_trunk, critic_trunk), (q1_target, q1), (q2_target, q2)):
            for t, s in zip(target.parameters(), source.parameters()):
                t.mul_(0.995).add_(s, alpha=0.005)


updates = int(sys.argv[1]) if len(sys.argv) > 1 else 30
for _ in range(3):
    update()
wall, cpu = time.perf_counter(), time.process_time()
for _ in range(updates):
    update()
wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
print(f"torch_cnn_sac_ms_per_update {1e3 * wall / updates:.1f} cpu {1e3 * cpu / updates:.1f}")
