// Autoencoder benchmark (issue 13): training time of the gripper spec's depth autoencoder (64×64×1,
// latent 100, batch 128, MSE + Adam) per 1000 images, i.e. per 1000 images of an epoch, on 1 and 2
// threads, beside PyTorch doing the same steps on one thread (tests/bench/autoencoder_epoch_torch.py),
// and the frozen encoder's forward time per observation (the spec says ≈ 0.3 ms). Prints Markdown.
#include <cstdio>
#include <ctime>
#include <string>

#include "bench_helpers.h"
#include "core/train/autoencoder_trainer.h"

namespace dojo::bench {
namespace {

double cpuSeconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

struct Timing {
  double wall = 0.0, cpu = 0.0;
};

// One short training run on random images (`batches` full batches plus the validation pass);
// the trainer's own epoch time, scaled to 1000 images.
Timing trainingPer1000(int threads, int batches) {
  const int images = batches * 128;
  // 10 % held out: ask for enough images that the training share is `batches` full batches.
  const int total = static_cast<int>(images / 0.9) + 1;
  core::Rng rng(1);
  Eigen::MatrixXf data(4096, total);
  for (Eigen::Index i = 0; i < data.size(); ++i) data.data()[i] = static_cast<float>(rng.uniform());
  core::AutoencoderModel model = core::AutoencoderModel::create({}, 1);
  const double cpuStart = cpuSeconds();
  const auto result = core::trainAutoencoder(model, data, {.epochs = 1, .batchSize = 128, .threads = threads});
  const double cpu = cpuSeconds() - cpuStart;
  const double per = 1000.0 / result.trainImages;
  return {result.epochs[0].seconds * per, cpu * per};
}

// Encoder forward on one observation, ms.
double encodeMs(int repeats) {
  core::AutoencoderModel model = core::AutoencoderModel::create({}, 1);
  nn::Matrix x = nn::Matrix::Random(4096, 1);
  model.encoder.forward(x);
  const double start = nowSeconds();
  for (int i = 0; i < repeats; ++i) model.encoder.forward(x);
  return (nowSeconds() - start) * 1000.0 / repeats;
}

// PyTorch's time per 1000 images, or negative when it is missing.
Timing torchPer1000(int batches) {
  const std::string script = std::string(DOJO_SOURCE_DIR) + "/tests/bench/autoencoder_epoch_torch.py";
  const std::string command = "/usr/bin/python3 " + script + " " + std::to_string(batches) + " 2>/dev/null";
  Timing t{-1.0, -1.0};
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return t;
  char line[256];
  while (std::fgets(line, sizeof line, pipe))
    if (std::sscanf(line, "torch_autoencoder_s_per_1000 %lf cpu %lf", &t.wall, &t.cpu) == 2) break;
  ::pclose(pipe);
  return t;
}

}  // namespace
}  // namespace dojo::bench

int main(int argc, char** argv) {
  using namespace dojo::bench;
  const int batches = argc > 1 ? std::atoi(argv[1]) : 4;
  std::printf("\n## Autoencoder training (64×64×1, latent 100, batch 128; %d batches)\n\n", batches);
  Table table({"implementation", "threads", "s per 1000 images (wall)", "CPU s per 1000", "epoch of 16 200 (wall)",
               "ratio to PyTorch (wall)"});
  const Timing torch = torchPer1000(batches);
  const Timing one = trainingPer1000(1, batches);
  const Timing two = trainingPer1000(2, batches);
  auto ratio = [&](const Timing& t) { return torch.wall > 0 ? format("%.2f", t.wall / torch.wall) : std::string("-"); };
  if (torch.wall > 0)
    table.row({"PyTorch", "1", format("%.3f", torch.wall), format("%.3f", torch.cpu),
               format("%.0f s", torch.wall * 16.2), "1.00"});
  else
    table.row({"PyTorch", "1", "missing", "-", "-", "-"});
  table.row({"RoboDojo", "1", format("%.3f", one.wall), format("%.3f", one.cpu), format("%.0f s", one.wall * 16.2),
             ratio(one)});
  table.row({"RoboDojo", "2", format("%.3f", two.wall), format("%.3f", two.cpu), format("%.0f s", two.wall * 16.2),
             ratio(two)});
  std::printf("\nencoder forward, one observation: %.3f ms (spec: about 0.3 ms)\n", encodeMs(200));
  return 0;
}
