"""Reference timing: one SAC update (twin Q, Polyak targets, auto entropy) in PyTorch on the CPU.

Same sizes as RoboDojo's SAC pendulum benchmark: observation 3, action 1, two hidden layers of
256 ReLU units, batch 256, one thread. Prints one line: `torch_sac_updates_per_s <value>`.
Run with Debian's interpreter: /usr/bin/python3 sac_update_torch.py [seconds]
Debian's torch calls libblas.so.3, which is OpenBLAS when libopenblas0-pthread is installed
(`scripts/install-deps.sh --bench` installs it); OpenBLAS is pinned to one thread too.
"""
import os
import sys
import time

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # before torch loads OpenBLAS
import torch  # noqa: E402
import torch.nn as nn

torch.set_num_threads(1)
torch.manual_seed(0)
OBS, ACT, HIDDEN, BATCH = 3, 1, 256, 256


def mlp(inputs, outputs):
    return nn.Sequential(nn.Linear(inputs, HIDDEN), nn.ReLU(), nn.Linear(HIDDEN, HIDDEN), nn.ReLU(),
                         nn.Linear(HIDDEN, outputs))


# Networks and optimizers as in Stable-Baselines3's SAC.
actor = mlp(OBS, 2 * ACT)
q1, q2 = mlp(OBS + ACT, 1), mlp(OBS + ACT, 1)
q1_target, q2_target = mlp(OBS + ACT, 1), mlp(OBS + ACT, 1)
q1_target.load_state_dict(q1.state_dict())
q2_target.load_state_dict(q2.state_dict())
log_alpha = torch.zeros(1, requires_grad=True)
actor_opt = torch.optim.Adam(actor.parameters(), lr=1e-3)
critic_opt = torch.optim.Adam(list(q1.parameters()) + list(q2.parameters()), lr=1e-3)
alpha_opt = torch.optim.Adam([log_alpha], lr=1e-3)
target_entropy = -float(ACT)

obs = torch.randn(BATCH, OBS)
act = torch.rand(BATCH, ACT) * 2 - 1
rew = torch.randn(BATCH, 1)
next_obs = torch.randn(BATCH, OBS)
done = torch.zeros(BATCH, 1)


def sample(o):
    mean, log_std = actor(o).chunk(2, dim=-1)
    log_std = log_std.clamp(-20, 2)
    std = log_std.exp()
    u = mean + std * torch.randn_like(mean)
    a = torch.tanh(u)
    logp = (-0.5 * ((u - mean) / std) ** 2 - log_std - 0.9189385332).sum(-1, keepdim=True)
    logp -= torch.log(1 - a * a + 1e-6).sum(-1, keepdim=True)
    return a, logp


def update():
    # Entropy coefficient.
    a, logp = sample(obs)
    alpha_loss = -(log_alpha * (logp + target_entropy).detach()).mean()
    alpha_opt.zero_grad()
    alpha_loss.backward()
    alpha_opt.step()
    alpha = log_alpha.exp().detach()
    # Critics.
    with torch.no_grad():
        na, nlogp = sample(next_obs)
        x = torch.cat([next_obs, na], 1)
        target_q = torch.min(q1_target(x), q2_target(x)) - alpha * nlogp
        y = rew + 0.99 * (1 - done) * target_q
    x = torch.cat([obs, act], 1)
    critic_loss = 0.5 * (((q1(x) - y) ** 2).mean() + ((q2(x) - y) ** 2).mean())
    critic_opt.zero_grad()
    critic_loss.backward()
    critic_opt.step()
    # Actor.
    xa = torch.cat([obs, a], 1)
    actor_loss = (alpha * logp - torch.min(q1(xa), q2(xa))).mean()
    actor_opt.zero_grad()
    actor_loss.backward()
    actor_opt.step()
    # Polyak targets.
    with torch.no_grad():
        for net, target in ((q1, q1_target), (q2, q2_target)):
            for p, tp in zip(net.parameters(), target.parameters()):
                tp.mul_(0.995).add_(p, alpha=0.005)


seconds = float(sys.argv[1]) if len(sys.argv) > 1 else 5.0
for _ in range(20):
    update()
count, start = 0, time.perf_counter()
while time.perf_counter() - start < seconds:
    update()
    count += 1
print(f"torch_sac_updates_per_s {count / (time.perf_counter() - start):.2f}")
