// The CNN trunk as a composite layer:
//   1. The inner layers (conv2d + relu per ConvSpec, then linear + relu) view consecutive pieces of the
//      slice the owning network binds, so optimizers, Polyak averaging and checkpoints see one vector.
//   2. Forward feeds the leading imageChannels of each column to the stack (the input itself when it is
//      all image, else a copy of those rows) and appends the extra inputs after the features.
//   3. Backward runs the stack on the feature rows of the gradient; the input gradient (image rows from
//      the first convolution, extra rows passed back) is skipped when the network does not need it.
#include "core/nn/image_features_layer.h"

#include <stdexcept>

#include "core/base/input_error.h"
#include "core/nn/activation_layers.h"
#include "core/nn/linear_layer.h"

namespace dojo::nn {
namespace {

core::InputError specError(const std::string& key, const std::string& message) {
  return core::InputError({"", 0, 0, key}, message);
}

}  // namespace

ImageFeaturesLayer::ImageFeaturesLayer(const ImageFeaturesSpec& spec) : m_spec(spec) {
  // Validate the geometry first so a bad config names its key.
  const ImageFeaturesSpec& s = spec;
  if (s.channels <= 0 || s.height <= 0 || s.width <= 0)
    throw specError("image_shape", "channels, height and width must be positive");
  if (s.imageChannels < 1 || s.imageChannels > s.channels)
    throw specError("extra_channels", "the CNN needs at least one of the " + std::to_string(s.channels) + " channels");
  for (int index : s.extraIndices)
    if (index < 0 || index >= inputSize())
      throw specError("extra_channels", "extra feature index " + std::to_string(index) + " is outside the input");
  if (s.conv.empty()) throw specError("conv", "needs at least one convolution");
  if (s.featuresDim <= 0) throw specError("features_dim", "must be positive");

  // conv → relu per ConvSpec, each fitting the previous output.
  int channels = s.imageChannels, height = s.height, width = s.width;
  for (std::size_t i = 0; i < s.conv.size(); ++i) {
    const ConvSpec& c = s.conv[i];
    if (c.filters <= 0 || c.kernel <= 0 || c.stride <= 0)
      throw specError("conv", "convolution " + std::to_string(i + 1) + ": filters, kernel and stride must be positive");
    if (c.kernel > height || c.kernel > width)
      throw specError("conv", "convolution " + std::to_string(i + 1) + ": kernel " + std::to_string(c.kernel) +
                                  " is larger than its " + std::to_string(height) + "×" + std::to_string(width) +
                                  " input");
    Conv2dShape shape;
    shape.inChannels = channels;
    shape.inHeight = height;
    shape.inWidth = width;
    shape.outChannels = c.filters;
    shape.kernel = c.kernel;
    shape.stride = c.stride;
    auto conv = std::make_unique<Conv2dLayer>(shape);
    channels = c.filters;
    height = shape.outHeight();
    width = shape.outWidth();
    m_layers.push_back(std::move(conv));
    m_layers.push_back(std::make_unique<ReluLayer>(channels * height * width));
  }
  m_layers.push_back(std::make_unique<LinearLayer>(channels * height * width, s.featuresDim));
  m_layers.push_back(std::make_unique<ReluLayer>(s.featuresDim));
}

int ImageFeaturesLayer::parameterCount() const {
  int count = 0;
  for (const auto& layer : m_layers) count += layer->parameterCount();
  return count;
}

void ImageFeaturesLayer::bindParameters(float* values, float* gradients) {
  for (const auto& layer : m_layers) {
    layer->bindParameters(values, gradients);
    values += layer->parameterCount();
    gradients += layer->parameterCount();
  }
}

void ImageFeaturesLayer::initialize(core::Rng& rng, Init, float) {
  for (const auto& layer : m_layers) layer->initialize(rng, Init::TorchDefault, 1.0f);
}

const Matrix& ImageFeaturesLayer::forward(const Matrix& input, bool training) {
  const Matrix* x = &input;
  const bool scaled = m_spec.inputScale != 1.0f;
  if (m_spec.imageChannels < m_spec.channels || scaled) {
    const Eigen::Index rows = static_cast<Eigen::Index>(m_spec.imageChannels) * m_spec.height * m_spec.width;
    m_image.resize(rows, input.cols());
    if (scaled)
      m_image = input.topRows(rows) * m_spec.inputScale;
    else
      m_image = input.topRows(rows);
    x = &m_image;
  }
  for (const auto& layer : m_layers) x = &layer->forward(*x, training);
  // [features; extras].
  m_output.resize(outputSize(), input.cols());
  m_output.topRows(m_spec.featuresDim) = *x;
  for (std::size_t i = 0; i < m_spec.extraIndices.size(); ++i)
    m_output.row(m_spec.featuresDim + static_cast<Eigen::Index>(i)) = input.row(m_spec.extraIndices[i]);
  return m_output;
}

const Matrix& ImageFeaturesLayer::backward(const Matrix& gradOutput) {
  m_gradFeatures.resize(m_spec.featuresDim, gradOutput.cols());
  m_gradFeatures = gradOutput.topRows(m_spec.featuresDim);
  const Matrix* g = &m_gradFeatures;
  for (auto it = m_layers.rbegin(); it != m_layers.rend(); ++it) g = &(*it)->backward(*g);
  if (!m_inputGradientNeeded) {
    m_gradInput.resize(0, gradOutput.cols());
    return m_gradInput;
  }
  // Image rows from the first convolution, zeros for the channels it does not see, extras passed back.
  m_gradInput.resize(inputSize(), gradOutput.cols());
  m_gradInput.setZero();
  m_gradInput.topRows(g->rows()) = *g * m_spec.inputScale;
  for (std::size_t i = 0; i < m_spec.extraIndices.size(); ++i)
    m_gradInput.row(m_spec.extraIndices[i]) += gradOutput.row(m_spec.featuresDim + static_cast<Eigen::Index>(i));
  return m_gradInput;
}

void ImageFeaturesLayer::saveState(core::BinaryWriter& out) const {
  const ImageFeaturesSpec& s = m_spec;
  for (int value : {s.channels, s.height, s.width, s.imageChannels, s.featuresDim}) out.write<std::int32_t>(value);
  out.write<std::int32_t>(static_cast<std::int32_t>(s.extraIndices.size()));
  for (int index : s.extraIndices) out.write<std::int32_t>(index);
  out.write<std::int32_t>(static_cast<std::int32_t>(s.conv.size()));
  for (const ConvSpec& c : s.conv)
    for (int value : {c.filters, c.kernel, c.stride}) out.write<std::int32_t>(value);
  // The input scale only when it is not 1, so files of unscaled trunks keep their earlier form.
  if (s.inputScale != 1.0f) out.write<float>(s.inputScale);
}

void ImageFeaturesLayer::loadState(core::BinaryReader& in) {
  // Read the stored spec and compare it whole with this layer's.
  ImageFeaturesSpec stored;
  for (int* field : {&stored.channels, &stored.height, &stored.width, &stored.imageChannels, &stored.featuresDim})
    *field = in.read<std::int32_t>();
  const auto extras = in.read<std::int32_t>();
  if (extras < 0 || extras > inputSize()) in.corrupt("image features extra count");
  for (int i = 0; i < extras; ++i) stored.extraIndices.push_back(in.read<std::int32_t>());
  const auto convs = in.read<std::int32_t>();
  if (convs < 0 || convs > 64) in.corrupt("image features convolution count");
  stored.conv.resize(static_cast<std::size_t>(convs));
  for (ConvSpec& c : stored.conv)
    for (int* field : {&c.filters, &c.kernel, &c.stride}) *field = in.read<std::int32_t>();
  stored.inputScale = in.atEnd() ? 1.0f : in.read<float>();
  if (!(stored == m_spec))
    throw core::InputError({in.source()},
                           "network architecture mismatch: the image features (image geometry, "
                           "convolutions, features_dim, extra features or input_scale) differ from this network's");
}

std::unique_ptr<Layer> ImageFeaturesLayer::cloneShape() const {
  auto copy = std::make_unique<ImageFeaturesLayer>(m_spec);
  copy->setInputGradientNeeded(m_inputGradientNeeded);
  return copy;
}

void ImageFeaturesLayer::setWorkers(WorkerPool* pool) {
  for (const auto& layer : m_layers) layer->setWorkers(pool);
}

void ImageFeaturesLayer::setInputGradientNeeded(bool needed) {
  m_inputGradientNeeded = needed;
  m_layers.front()->setInputGradientNeeded(needed);
}

long long ImageFeaturesLayer::forwardMacs() const {
  long long macs = 0;
  for (const auto& layer : m_layers) {
    if (const auto* conv = dynamic_cast<const Conv2dLayer*>(layer.get()))
      macs += static_cast<long long>(conv->shape().outputSize()) * conv->shape().patchSize();
    else if (const auto* linear = dynamic_cast<const LinearLayer*>(layer.get()))
      macs += static_cast<long long>(linear->inputSize()) * linear->outputSize();
  }
  return macs;
}

std::vector<ConvSpec> convPreset(const std::string& name) {
  if (name == "nature_cnn") return {{32, 8, 4}, {64, 4, 2}, {64, 3, 1}};
  if (name == "mnih2013") return {{16, 8, 4}, {32, 4, 2}};
  if (name == "seed_pong") return {{16, 8, 8}, {32, 4, 4}};
  throw std::invalid_argument("convPreset: unknown preset " + name);
}

}  // namespace dojo::nn
