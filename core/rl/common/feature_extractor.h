#pragma once
// The feature extractor of the off-policy learners: a plain MLP on the flat observation, or a CNN
// trunk over an image observation (named presets or a custom convolution list), described once as
// ParamSpecs that SAC and DQN both bind.

#include <vector>

#include "core/env/space.h"
#include "core/nn/image_features_layer.h"
#include "core/nn/network.h"
#include "core/params/param_spec.h"

namespace dojo::rl {

/// What sits between the observation and the learner's MLP heads.
enum class Extractor {
  Mlp,        ///< none: the heads read the flat observation
  NatureCnn,  ///< Mnih et al. 2015: 32@8×8 s4 → 64@4×4 s2 → 64@3×3 s1
  Mnih2013,   ///< Mnih et al. 2013: 16@8×8 s4 → 32@4×4 s2
  SeedPong,   ///< the gym study seed's Pong net: 16@8×8 s8 → 32@4×4 s4
  Custom      ///< the `conv` list
};

/// Keys of the extractor (group "Network"). The image is the observation Box of shape {C, H, W}
/// (channel-major); its last `extra_channels` channels are not convolved: each contributes its pixel
/// [0, 0] as one extra feature after the CNN's FC layer (the gripper seed's width channel).
struct ExtractorSettings {
  Extractor extractor = Extractor::Mlp;
  /// Custom convolutions as flat triples filters, kernel, stride (conv).
  std::vector<int> conv = {32, 8, 4, 64, 4, 2, 64, 3, 1};
  /// Width of the FC ReLU layer after the convolutions (features_dim).
  int featuresDim = 512;
  /// Trailing observation channels passed as one value each (their pixel [0, 0]) (extra_channels).
  int extraChannels = 0;
  /// Factor on the image before the CNN (input_scale); 1/255 for 8-bit pixels.
  double inputScale = 1.0;
  /// Threads the learner's networks split each minibatch over (learner_threads); results are
  /// deterministic for a fixed count.
  int learnerThreads = 1;

  /// True for the CNN extractors.
  bool usesCnn() const { return extractor != Extractor::Mlp; }

  template <class Binder>
  void describeExtractor(Binder& b) {
    b.enumField(extractor,
                {.key = "extractor",
                 .label = "Feature extractor",
                 .help = "mlp: the heads read the flat observation; the others put a CNN over an image observation "
                         "(Box {C, H, W}): nature_cnn (Mnih 2015), mnih2013, seed_pong (stride 8/4), custom (conv).",
                 .group = "Network"},
                {{"mlp", Extractor::Mlp},
                 {"nature_cnn", Extractor::NatureCnn},
                 {"mnih2013", Extractor::Mnih2013},
                 {"seed_pong", Extractor::SeedPong},
                 {"custom", Extractor::Custom}});
    b.field(conv, {.key = "conv",
                   .label = "Convolutions",
                   .help = "For extractor custom: filters, kernel, stride of each convolution, flattened (valid "
                           "padding, ReLU after each).",
                   .min = 1,
                   .max = 4096,
                   .group = "Network"});
    b.field(featuresDim, {.key = "features_dim",
                          .label = "CNN features",
                          .help = "Width of the fully connected ReLU layer after the convolutions.",
                          .min = 1,
                          .max = 8192,
                          .group = "Network"});
    b.field(extraChannels, {.key = "extra_channels",
                            .label = "Extra channels",
                            .help = "Trailing image channels that are not convolved; each adds its pixel [0, 0] "
                                    "after the CNN features (e.g. the gripper width channel).",
                            .min = 0,
                            .max = 64,
                            .group = "Network"});
    b.field(inputScale, {.key = "input_scale",
                         .label = "Image input scale",
                         .help = "Factor applied to the image before the first convolution: 0.00392156862745098 "
                                 "(1/255) turns 8-bit pixels (Pong's frames) into [0, 1] as SB3 does; the replay "
                                 "buffer still stores the pixels as bytes.",
                         .min = 1e-6,
                         .max = 1e6,
                         .group = "Network"});
    b.field(learnerThreads, {.key = "learner_threads",
                             .label = "Learner threads",
                             .help = "Threads each minibatch is split over in the network layers (deterministic "
                                     "for a fixed count; 1 is single-threaded).",
                             .min = 1,
                             .max = 64,
                             .group = "Network"});
  }
};

/// The CNN trunk's spec for an observation space; a space that is not a Box {C, H, W}, extra channels
/// that leave no image, or a malformed conv list throw core::InputError naming the key.
nn::ImageFeaturesSpec imageFeaturesSpec(const ExtractorSettings& settings, const core::Space& observation);

/// A network holding only the trunk (initialized from `rng`), or an empty network for the MLP extractor.
/// The trunk never computes a gradient with respect to the observation.
nn::Network makeTrunk(const ExtractorSettings& settings, const core::Space& observation, core::Rng& rng);

/// Features the heads see per sample: the trunk's output, or the observation size without a trunk.
int featureSize(const nn::Network& trunk, const core::Space& observation);

/// The pool of `learner_threads` threads, or nullptr for one thread.
nn::SharedWorkerPool makeWorkers(const ExtractorSettings& settings);

}  // namespace dojo::rl
