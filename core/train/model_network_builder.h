#pragma once
// Rebuilds a policy network from what a model file says about each layer (the JSON and ONNX
// readers fill LayerData; one builder validates sizes and values and makes the nn::Network).

#include <string>
#include <vector>

#include "core/base/input_error.h"
#include "core/nn/conv2d_layer.h"
#include "core/nn/image_features_layer.h"
#include "core/nn/network.h"

namespace dojo::core {

/// One layer as a model file stores it. Matrices are row-major: a Linear weight out × in, a
/// convolution's filters out × (in · k²) with column (c·k + ky)·k + kx.
struct LayerData {
  /// "linear", "conv2d", "tanh", "relu", "sigmoid", "swish", "identity", "layer_norm",
  /// "batch_norm" or "image_features".
  std::string kind;
  int in = 0;
  int out = 0;
  /// Where the layer is described (file and key), for errors.
  InputLocation where;
  std::vector<float> weight, bias;                  // linear, conv2d; layer_norm gain is `weight`
  std::vector<float> runningMean, runningVariance;  // batch_norm (gamma is `weight`, beta `bias`)
  nn::Conv2dShape conv;                             // conv2d
  nn::ImageFeaturesSpec image;                      // image_features
  std::vector<LayerData> inner;                     // image_features: conv2d, relu, …, linear, relu
};

/// The network of `layers`, with their parameters and state. Throws InputError at the first
/// layer whose kind is unknown, whose sizes do not chain, or whose values are missing or not finite.
nn::Network buildModelNetwork(const std::vector<LayerData>& layers);

}  // namespace dojo::core
