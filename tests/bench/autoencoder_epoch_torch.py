"""Reference timing: autoencoder training steps in PyTorch on the CPU, the same work as bench_autoencoder.

The gripper spec's depth autoencoder: 64×64×1 → Conv 32@7×7 s2, 32@5×5 s2, 32@3×3 s2 ('same'
padding k//2, LeakyReLU 0.1) → 2048 → Dense 100 LeakyReLU; decoder Dense 2048 LeakyReLU, then
three times nearest ×2 upsampling and a stride-1 conv (3, 5, 7; the last linear, 1 filter). MSE,
Adam 2e-4, batch 128, one thread. Prints `torch_autoencoder_s_per_1000 <wall> cpu <cpu>`.
Run with Debian's interpreter: /usr/bin/python3 autoencoder_epoch_torch.py [batches]
"""
import os
import sys
import time

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # before torch loads OpenBLAS
import torch  # noqa: E402
import torch.nn as nn  # noqa: E402

torch.set_num_threads(1)
torch.manual_seed(0)
BATCH = 128


def leaky():
    return nn.LeakyReLU(0.1)


encoder = nn.Sequential(
    nn.Conv2d(1, 32, 7, 2, 3), leaky(), nn.Conv2d(32, 32, 5, 2, 2), leaky(), nn.Conv2d(32, 32, 3, 2, 1), leaky(),
    nn.Flatten(), nn.Linear(2048, 100), leaky())
decoder = nn.Sequential(
    nn.Linear(100, 2048), leaky(), nn.Unflatten(1, (32, 8, 8)),
    nn.Upsample(scale_factor=2, mode="nearest"), nn.Conv2d(32, 32, 3, 1, 1), leaky(),
    nn.Upsample(scale_factor=2, mode="nearest"), nn.Conv2d(32, 32, 5, 1, 2), leaky(),
    nn.Upsample(scale_factor=2, mode="nearest"), nn.Conv2d(32, 1, 7, 1, 3))
model = nn.Sequential(encoder, decoder)
optimizer = torch.optim.Adam(model.parameters(), lr=2e-4)
images = torch.rand(BATCH, 1, 64, 64)


def step():
    optimizer.zero_grad()
    loss = nn.functional.mse_loss(model(images), images)
    loss.backward()
    optimizer.step()


batches = int(sys.argv[1]) if len(sys.argv) > 1 else 4
step()  # warm-up
wall, cpu = time.perf_counter(), time.process_time()
for _ in range(batches):
    step()
wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
per1000 = 1000.0 / (batches * BATCH)
print(f"torch_autoencoder_s_per_1000 {wall * per1000:.4f} cpu {cpu * per1000:.4f}")
