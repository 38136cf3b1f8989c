// Autoencoder training:
//   1. A seeded permutation splits the images: its last validationFraction are held out.
//   2. Each epoch reshuffles the training indices (same Rng), runs each minibatch through
//      decoder(encoder(x)) in chunks of 16 images (gradients accumulated, weighted by share), takes
//      the MSE against x (mean over pixels and images, as Keras' 'mse' and PyTorch's MSELoss) and
//      steps one Adam over the encoder and one over the decoder.
//   3. After the epoch the validation MSE decides: a new best keeps a copy of both networks; after
//      `patience` epochs without one, training stops. The best copy is put back at the end.
#include "core/train/autoencoder_trainer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

#include "core/base/input_error.h"
#include "core/base/rng.h"
#include "core/nn/loss.h"
#include "core/nn/optimizer.h"

namespace dojo::core {
namespace {

// Images per forward/backward pass inside a minibatch (memory, not the optimization's batch size).
constexpr std::size_t kChunk = 16;

// Fisher–Yates with our Rng, so the order is the same on every platform.
void shuffle(std::vector<int>& indices, Rng& rng) {
  for (std::size_t i = indices.size(); i > 1; --i) std::swap(indices[i - 1], indices[rng.integer(i)]);
}

// Copies the images at indices[begin, end) into `batch`'s columns.
void gather(const Eigen::MatrixXf& images, const std::vector<int>& indices, std::size_t begin, std::size_t end,
            nn::Matrix& batch) {
  batch.resize(images.rows(), static_cast<Eigen::Index>(end - begin));
  for (std::size_t i = begin; i < end; ++i) batch.col(static_cast<Eigen::Index>(i - begin)) = images.col(indices[i]);
}

}  // namespace

void validateAutoencoderTrainOptions(const AutoencoderTrainOptions& o) {
  if (o.epochs < 1) throw InputError({.key = "--epochs"}, "must be at least 1, got " + std::to_string(o.epochs));
  if (o.batchSize < 1) throw InputError({.key = "--batch"}, "must be at least 1, got " + std::to_string(o.batchSize));
  if (!(o.learningRate > 0.0) || !std::isfinite(o.learningRate))
    throw InputError({.key = "--learning-rate"}, "must be positive");
  if (!(o.validationFraction > 0.0 && o.validationFraction < 1.0))
    throw InputError({.key = "--validation"}, "must be in (0, 1), got " + std::to_string(o.validationFraction));
  if (o.patience < 0) throw InputError({.key = "--patience"}, "must not be negative");
  if (o.threads < 1) throw InputError({.key = "--threads"}, "must be at least 1");
}

double reconstructionMse(AutoencoderModel& model, const Eigen::MatrixXf& images, int batchSize) {
  batchSize = std::min(batchSize, static_cast<int>(kChunk));
  // Sum of squared errors in double, batch by batch, divided once at the end.
  if (images.cols() == 0) return 0.0;
  double sum = 0.0;
  for (Eigen::Index begin = 0; begin < images.cols(); begin += batchSize) {
    const Eigen::Index count = std::min<Eigen::Index>(batchSize, images.cols() - begin);
    const nn::Matrix batch = images.middleCols(begin, count);
    const nn::Matrix& output = model.reconstruct(batch);
    sum += (output - batch).cast<double>().squaredNorm();
  }
  return sum / static_cast<double>(images.size());
}

AutoencoderTrainResult trainAutoencoder(AutoencoderModel& model, const Eigen::MatrixXf& images,
                                        const AutoencoderTrainOptions& options, const AutoencoderEpochCallback& onEpoch,
                                        const AutoencoderBatchCallback& onBatch) {
  validateAutoencoderTrainOptions(options);
  if (images.rows() != model.spec.imageSize())
    throw InputError({.key = "images"}, "images have " + std::to_string(images.rows()) + " values, the model takes " +
                                            std::to_string(model.spec.imageSize()));
  const int count = static_cast<int>(images.cols());
  const int validationCount = static_cast<int>(std::lround(count * options.validationFraction));
  if (validationCount < 1 || count - validationCount < 1)
    throw InputError({.key = "images"},
                     "need at least one training and one validation image, got " + std::to_string(count) + " images");

  // The split: a seeded permutation, the tail held out.
  Rng rng(options.seed ^ 0x5AE5AE5AE5ull);
  std::vector<int> order(static_cast<std::size_t>(count));
  std::iota(order.begin(), order.end(), 0);
  shuffle(order, rng);
  std::vector<int> trainIndices(order.begin(), order.end() - validationCount);
  Eigen::MatrixXf validation(images.rows(), validationCount);
  for (int i = 0; i < validationCount; ++i) validation.col(i) = images.col(order[count - validationCount + i]);

  // Threads, optimizers and the buffers reused by every step.
  if (options.threads > 1) {
    auto pool = std::make_shared<nn::WorkerPool>(options.threads);
    model.encoder.setWorkers(pool);
    model.decoder.setWorkers(pool);
  }
  model.encoder.setInputGradientNeeded(false);
  nn::OptimizerOptions adam;
  adam.kind = nn::OptimizerOptions::Kind::Adam;
  adam.learningRate = options.learningRate;
  adam.epsilon = 1e-7;  // Keras' Adam default
  nn::Optimizer encoderOptimizer(adam, static_cast<int>(model.encoder.parameters().size()));
  nn::Optimizer decoderOptimizer(adam, static_cast<int>(model.decoder.parameters().size()));
  nn::Matrix batch, gradient;

  AutoencoderTrainResult result;
  result.trainImages = static_cast<int>(trainIndices.size());
  result.validationImages = validationCount;
  nn::Vector bestEncoder = model.encoder.parameters(), bestDecoder = model.decoder.parameters();
  double best = INFINITY;
  int sinceBest = 0;
  const int batches = static_cast<int>((trainIndices.size() + options.batchSize - 1) / options.batchSize);
  for (int epoch = 1; epoch <= options.epochs; ++epoch) {
    // One pass over the shuffled training images.
    shuffle(trainIndices, rng);
    const auto start = std::chrono::steady_clock::now();
    double lossSum = 0.0;
    for (int b = 0; b < batches; ++b) {
      const std::size_t begin = static_cast<std::size_t>(b) * options.batchSize;
      const std::size_t end = std::min(trainIndices.size(), begin + options.batchSize);
      model.encoder.zeroGradients();
      model.decoder.zeroGradients();
      // The batch in chunks of kChunk images: the convolutions' im2col buffers grow with the images
      // they hold (64 × 64 × 32 × 7² floats per image), so a whole batch of 128 would need gigabytes.
      // Each chunk's MSE gradient is weighted by its share of the batch, so the summed gradients are
      // exactly the batch mean's.
      double batchLoss = 0.0;
      for (std::size_t first = begin; first < end; first += kChunk) {
        const std::size_t last = std::min(end, first + kChunk);
        const float share = static_cast<float>(last - first) / static_cast<float>(end - begin);
        gather(images, trainIndices, first, last, batch);
        const nn::Matrix& latent = model.encoder.forward(batch, true);
        const nn::Matrix& output = model.decoder.forward(latent, true);
        batchLoss += share * nn::mseLoss(output, batch, gradient);
        gradient *= share;
        model.encoder.backward(model.decoder.backward(gradient));
      }
      lossSum += batchLoss;
      encoderOptimizer.step(model.encoder.parameters(), model.encoder.gradients());
      decoderOptimizer.step(model.decoder.parameters(), model.decoder.gradients());
      if (onBatch) onBatch(epoch, b + 1, batches);
    }
    AutoencoderEpoch e;
    e.epoch = epoch;
    e.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    e.trainMse = lossSum / batches;
    e.validationMse = reconstructionMse(model, validation);

    // Early stopping on the validation MSE; the best weights are kept aside.
    e.best = e.validationMse < best;
    if (e.best) {
      best = e.validationMse;
      result.bestEpoch = epoch;
      bestEncoder = model.encoder.parameters();
      bestDecoder = model.decoder.parameters();
      sinceBest = 0;
    } else {
      ++sinceBest;
    }
    result.epochs.push_back(e);
    const bool keepGoing = !onEpoch || onEpoch(e);
    if (!keepGoing || (options.patience > 0 && sinceBest >= options.patience)) {
      result.stoppedEarly = epoch < options.epochs;
      break;
    }
  }
  model.encoder.parameters() = bestEncoder;
  model.decoder.parameters() = bestDecoder;
  model.encoder.setInputGradientNeeded(true);
  result.bestValidationMse = best;
  return result;
}

}  // namespace dojo::core
