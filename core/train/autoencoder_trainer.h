#pragma once
// Training an autoencoder on images (gripper-spec §2): MSE, Adam, minibatches, a held-out
// validation split and early stopping on its loss.

#include <cstdint>
#include <functional>
#include <vector>

#include "core/train/autoencoder_file.h"

namespace dojo::core {

/// Settings of `robodojo autoencoder train`; the defaults are the spec's.
struct AutoencoderTrainOptions {
  /// Passes over the training images (≥ 1).
  int epochs = 120;
  /// Images per Adam step (≥ 1).
  int batchSize = 128;
  /// Adam's step size.
  double learningRate = 2e-4;
  /// Share of the images held out for validation, in (0, 1).
  double validationFraction = 0.1;
  /// Stop after this many epochs without a better validation MSE (0: never stop early).
  int patience = 25;
  /// Seed of the initialization, the split and the shuffles.
  std::uint64_t seed = 1;
  /// Threads the networks split each batch over (1: the calling thread only).
  int threads = 1;
};

/// What one epoch gave.
struct AutoencoderEpoch {
  /// 1-based epoch number.
  int epoch = 0;
  /// Mean of the minibatch MSEs of the epoch (while the weights moved).
  double trainMse = 0.0;
  /// MSE over the held-out images after the epoch.
  double validationMse = 0.0;
  /// Wall time of the epoch's training steps in seconds (validation not included).
  double seconds = 0.0;
  /// Whether this epoch's validation MSE is the best so far.
  bool best = false;
};

/// The outcome of a training run.
struct AutoencoderTrainResult {
  std::vector<AutoencoderEpoch> epochs;
  /// Epoch whose weights the model holds at the end (the best validation MSE).
  int bestEpoch = 0;
  double bestValidationMse = 0.0;
  /// True when patience ran out before the last epoch.
  bool stoppedEarly = false;
  /// Images trained on and held out.
  int trainImages = 0;
  int validationImages = 0;
};

/// Called after every minibatch with (batch index within the epoch, batches per epoch).
using AutoencoderBatchCallback = std::function<void(int epoch, int batch, int batches)>;
/// Called after every epoch; returning false stops training (as if patience had run out).
using AutoencoderEpochCallback = std::function<bool(const AutoencoderEpoch&)>;

/// Trains `model` on `images` (one per column, model.spec.imageSize() rows): a seeded shuffle puts
/// validationFraction of them aside, every epoch visits the rest in a fresh seeded order in
/// minibatches (the last one smaller), and the weights of the best validation epoch are kept. Same
/// seed, images and thread count → same bits. Throws InputError (key "--…" style names of the
/// options) for bad options or too few images.
AutoencoderTrainResult trainAutoencoder(AutoencoderModel& model, const Eigen::MatrixXf& images,
                                        const AutoencoderTrainOptions& options,
                                        const AutoencoderEpochCallback& onEpoch = {},
                                        const AutoencoderBatchCallback& onBatch = {});

/// Throws InputError naming the flag ("--epochs", "--batch", ...) of the first bad option.
void validateAutoencoderTrainOptions(const AutoencoderTrainOptions& options);

/// Mean squared reconstruction error over `images`, in batches of `batchSize`.
double reconstructionMse(AutoencoderModel& model, const Eigen::MatrixXf& images, int batchSize = 256);

}  // namespace dojo::core
