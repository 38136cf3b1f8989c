#pragma once
// The `trainer.observation` and `trainer.encoder_file` keys: what a learner observes of a scene.

#include <string>

#include "core/params/param_binding.h"

namespace dojo::core {

/// Which observation the learner sees.
struct ObservationSettings {
  /// "scene": the scene's own observation; "encoder": its image replaced by a frozen encoder's
  /// features (core/env/encoded_observation_env.h), the encoder read from encoderFile.
  std::string observation = "scene";
  /// An autoencoder file written by `robodojo autoencoder train` (its encoder.ae), used when
  /// observation is "encoder".
  std::string encoderFile;

  template <class Binder>
  void describe(Binder& b) {
    b.field(observation, {.key = "observation",
                          .label = "Observation",
                          .help = "scene: the scene's observation; encoder: its image replaced by the latent "
                                  "features of a frozen autoencoder (encoder_file).",
                          .group = "Observation",
                          .when = ApplyWhen::Restart,
                          .choices = {"scene", "encoder"}});
    b.field(encoderFile, {.key = "encoder_file",
                          .label = "Encoder file",
                          .help = "Autoencoder file from robodojo autoencoder train, used by observation: encoder.",
                          .group = "Observation",
                          .when = ApplyWhen::Restart});
  }
};

}  // namespace dojo::core
