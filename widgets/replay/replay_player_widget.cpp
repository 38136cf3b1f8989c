// ReplayPlayerWidget: a recorded episode shown frame by frame.
//
// 1. Frame t shows the poses and observation before step t, the action taken and what the step
//    earned; the slider, the buttons, playback and clicks in the plot all go through setFrame().
// 2. Playback is driven by a ~60 Hz timer and a wall clock: elapsed seconds × speed accumulate and
//    every whole recorded time step advances one frame, so 1× is real time at any frame rate and
//    10× of a 50 Hz scene skips frames rather than falling behind.
// 3. The plot shows the reward and each term times its recorded weight (so they add up to the
//    reward), plus the re-scored reward once a weight differs; a vertical line marks the frame.
// 4. Re-scoring recomputes Σ_t Σ_k w_k · term_k(t) with core's rescoreEpisode on every edit.
#include "widgets/replay/replay_player_widget.h"

#include <algorithm>
#include <cmath>

#include <qcustomplot.h>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QSplitter>
#include <QTimer>
#include <QVBoxLayout>

#include "core/base/input_error.h"
#include "widgets/camera/camera_view_widget.h"
#include "widgets/viewport/viewport_widget.h"

namespace dojo::widgets {
namespace {

constexpr double kMinSpeed = 0.1;
constexpr double kMaxSpeed = 10.0;
constexpr int kTickMs = 16;

QString number(double value) { return QString::number(value, 'g', 6); }

// Distinct colours for the term curves (the reward is drawn in black).
QColor termColor(int k) {
  static const QColor colors[] = {QColor(31, 119, 180), QColor(255, 127, 14),  QColor(44, 160, 44),
                                  QColor(214, 39, 40),  QColor(148, 103, 189), QColor(140, 86, 75)};
  return colors[k % 6];
}

}  // namespace

ReplayPlayerWidget::ReplayPlayerWidget(QWidget* parent) : QWidget(parent) {
  buildUi();
  m_timer = new QTimer(this);
  m_timer->setInterval(kTickMs);
  connect(m_timer, &QTimer::timeout, this, &ReplayPlayerWidget::onTick);
  updateFrameViews();
}

ReplayPlayerWidget::~ReplayPlayerWidget() = default;

QSize ReplayPlayerWidget::sizeHint() const { return {1100, 700}; }

void ReplayPlayerWidget::buildUi() {
  // Left: title, viewport (with the overlay on top of it) and the plot, in a vertical splitter.
  m_title = new QLabel(tr("No replay loaded"), this);
  m_title->setTextInteractionFlags(Qt::TextSelectableByMouse);
  m_viewport = new ViewportWidget(this);
  m_overlay = new QLabel(m_viewport);
  m_overlay->setObjectName("replayOverlay");
  m_overlay->setStyleSheet(
      "QLabel { background: rgba(255, 255, 255, 200); color: black; padding: 4px; "
      "font-family: monospace; }");
  m_overlay->setAttribute(Qt::WA_TransparentForMouseEvents);
  m_plot = new QCustomPlot(this);
  m_plot->setMinimumHeight(210);
  m_plot->xAxis->setLabel(tr("step"));
  m_plot->legend->setVisible(true);
  m_plot->legend->setFont(QFont(font().family(), 7));
  m_plot->legend->setBrush(QColor(255, 255, 255, 190));
  m_plot->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);
  m_cursor = new QCPItemStraightLine(m_plot);
  m_cursor->setPen(QPen(QColor(200, 0, 0), 1.5));
  connect(m_plot, &QCustomPlot::mousePress, this, [this](QMouseEvent* event) {
    if (m_loaded) setFrame(static_cast<int>(std::lround(m_plot->xAxis->pixelToCoord(event->position().x()))));
  });
  // The recorded camera images beside the view (shown only for episodes with cameras).
  m_cameraView = new CameraViewWidget(this);
  m_cameraView->hide();
  auto* top = new QSplitter(Qt::Horizontal, this);
  top->addWidget(m_viewport);
  top->addWidget(m_cameraView);
  top->setStretchFactor(0, 3);
  top->setStretchFactor(1, 2);
  auto* splitter = new QSplitter(Qt::Vertical, this);
  splitter->addWidget(top);
  splitter->addWidget(m_plot);
  splitter->setStretchFactor(0, 5);
  splitter->setStretchFactor(1, 2);

  // Transport row: start, back, play, forward, end, timeline, frame counter, speed.
  auto* transport = new QHBoxLayout;
  auto button = [&](const QString& text, const QString& tip) {
    auto* b = new QPushButton(text, this);
    b->setToolTip(tip);
    b->setMaximumWidth(64);
    transport->addWidget(b);
    return b;
  };
  m_startButton = button(tr("|<"), tr("First frame"));
  m_backButton = button(tr("<"), tr("One frame back"));
  m_playButton = button(tr("Play"), tr("Play or pause (real time at 1×)"));
  m_forwardButton = button(tr(">"), tr("One frame forward"));
  m_endButton = button(tr(">|"), tr("Last frame"));
  m_timeline = new QSlider(Qt::Horizontal, this);
  m_timeline->setObjectName("replayTimeline");
  m_timeline->setRange(0, 0);
  transport->addWidget(m_timeline, 1);
  m_frameLabel = new QLabel(this);
  m_frameLabel->setMinimumWidth(110);
  transport->addWidget(m_frameLabel);
  transport->addWidget(new QLabel(tr("Speed"), this));
  m_speedBox = new QDoubleSpinBox(this);
  m_speedBox->setRange(kMinSpeed, kMaxSpeed);
  m_speedBox->setDecimals(2);
  m_speedBox->setSingleStep(0.25);
  m_speedBox->setSuffix(QString::fromUtf8("×"));
  m_speedBox->setValue(1.0);
  m_speedBox->setToolTip(tr("Playback speed as a multiple of real time (0.1× to 10×)"));
  transport->addWidget(m_speedBox);
  connect(m_startButton, &QPushButton::clicked, this, [this] {
    pause();
    setFrame(0);
  });
  connect(m_endButton, &QPushButton::clicked, this, [this] {
    pause();
    setFrame(frameCount() - 1);
  });
  connect(m_backButton, &QPushButton::clicked, this, &ReplayPlayerWidget::stepBackward);
  connect(m_forwardButton, &QPushButton::clicked, this, &ReplayPlayerWidget::stepForward);
  connect(m_playButton, &QPushButton::clicked, this, &ReplayPlayerWidget::togglePlay);
  connect(m_timeline, &QSlider::valueChanged, this, [this](int value) {
    if (value != m_frame) setFrame(value);
  });
  connect(m_speedBox, &QDoubleSpinBox::valueChanged, this, [this](double value) {
    if (value != m_speed) setSpeed(value);
  });

  // Right: the re-score panel (one weight per term, old and new return).
  auto* rescoreBox = new QGroupBox(tr("Re-score"), this);
  auto* rescoreLayout = new QVBoxLayout(rescoreBox);
  auto* help = new QLabel(tr("Edit the reward weights to see what this episode would have returned."), rescoreBox);
  help->setWordWrap(true);
  rescoreLayout->addWidget(help);
  m_termPanel = new QWidget(rescoreBox);
  new QFormLayout(m_termPanel);
  rescoreLayout->addWidget(m_termPanel);
  auto* reset = new QPushButton(tr("Recorded weights"), rescoreBox);
  reset->setToolTip(tr("Put every weight back to the one the episode was recorded with"));
  connect(reset, &QPushButton::clicked, this, &ReplayPlayerWidget::resetWeights);
  rescoreLayout->addWidget(reset);
  m_oldReturnLabel = new QLabel(rescoreBox);
  m_newReturnLabel = new QLabel(rescoreBox);
  m_newReturnLabel->setObjectName("newReturn");
  m_changeLabel = new QLabel(rescoreBox);
  for (QLabel* label : {m_oldReturnLabel, m_newReturnLabel, m_changeLabel}) {
    label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    rescoreLayout->addWidget(label);
  }
  rescoreLayout->addStretch(1);
  rescoreBox->setMinimumWidth(220);
  rescoreBox->setMaximumWidth(320);

  // Assemble.
  auto* left = new QVBoxLayout;
  left->addWidget(m_title);
  left->addWidget(splitter, 1);
  left->addLayout(transport);
  auto* root = new QHBoxLayout(this);
  root->addLayout(left, 1);
  root->addWidget(rescoreBox);
}

bool ReplayPlayerWidget::openFile(const QString& path, QString* error) {
  // Read and validate in core; any problem is one line naming the file.
  core::ReplayEpisode episode;
  try {
    episode = core::readReplayFile(path.toStdString());
  } catch (const std::exception& e) {
    const QString message = QString::fromStdString(e.what());
    if (error) *error = message;
    emit loadFailed(message);
    return false;
  }
  m_path = path;
  setEpisode(std::move(episode), QFileInfo(path).fileName());
  emit episodeLoaded(path);
  return true;
}

void ReplayPlayerWidget::setEpisode(core::ReplayEpisode episode, const QString& sourceName) {
  pause();
  if (sourceName.isEmpty()) m_path.clear();
  m_episode = std::move(episode);
  m_loaded = true;
  m_frame = 0;

  // Title: what the episode is and why it was kept.
  const core::ReplayHeader& h = m_episode.header;
  const QString what = h.source == core::ReplaySource::Evaluation
                           ? tr("evaluation at step %1").arg(h.runStep)
                           : tr("episode %1 (step %2)").arg(h.episode).arg(h.runStep);
  m_title->setText(tr("%1 — %2 / %3, %4, %5 steps, return %6%7")
                       .arg(sourceName.isEmpty() ? tr("replay") : sourceName, QString::fromStdString(h.sceneId),
                            QString::fromStdString(h.algorithmId), what)
                       .arg(m_episode.steps())
                       .arg(number(h.recordedReturn))
                       .arg(h.reasons.empty() ? QString() : tr(", kept as %1").arg(QString::fromStdString(h.reasons))));

  // Scene, timeline, plot and weights for the new episode.
  m_viewport->setRenderDescription(h.render);
  m_cameraView->setVisible(!m_episode.cameras.empty());
  if (m_episode.cameras.empty()) m_cameraView->clear();
  {
    const QSignalBlocker block(m_timeline);
    m_timeline->setRange(0, std::max(0, m_episode.steps() - 1));
    m_timeline->setValue(0);
  }
  Eigen::VectorXd weights(static_cast<Eigen::Index>(h.terms.size()));
  for (std::size_t k = 0; k < h.terms.size(); ++k) weights[static_cast<Eigen::Index>(k)] = h.terms[k].weight;
  m_rescore = core::rescoreEpisode(m_episode, weights);
  m_weightsEdited = false;
  rebuildTermPanel();
  rebuildPlot();
  updateRescoreLabels();
  updateFrameViews();
  if (sourceName.isEmpty()) emit episodeLoaded(QString());
}

void ReplayPlayerWidget::rebuildTermPanel() {
  // One spin box per term, starting at the recorded weight.
  auto* form = static_cast<QFormLayout*>(m_termPanel->layout());
  while (form->rowCount() > 0) form->removeRow(0);
  m_weightBoxes.clear();
  for (const core::ReplayTerm& term : m_episode.header.terms) {
    auto* box = new QDoubleSpinBox(m_termPanel);
    box->setRange(-1e6, 1e6);
    box->setDecimals(6);
    box->setSingleStep(0.1);
    box->setValue(term.weight);
    box->setObjectName(QString::fromStdString("weight_" + term.key));
    box->setToolTip(tr("Weight of %1 (recorded: %2)").arg(QString::fromStdString(term.label), number(term.weight)));
    connect(box, &QDoubleSpinBox::valueChanged, this, &ReplayPlayerWidget::onWeightEdited);
    form->addRow(QString::fromStdString(term.key), box);
    m_weightBoxes.push_back(box);
  }
}

void ReplayPlayerWidget::rebuildPlot() {
  // The reward and each weighted term per step; the re-scored reward is added on demand.
  m_plot->clearGraphs();
  const int steps = m_episode.steps();
  QVector<double> x(steps), y(steps);
  for (int t = 0; t < steps; ++t) x[t] = t;
  QCPGraph* reward = m_plot->addGraph();
  reward->setName(tr("reward"));
  reward->setPen(QPen(Qt::black, 2));
  for (int t = 0; t < steps; ++t) y[t] = m_episode.rewards[t];
  reward->setData(x, y, true);
  for (std::size_t k = 0; k < m_episode.header.terms.size(); ++k) {
    const auto& term = m_episode.header.terms[k];
    QCPGraph* graph = m_plot->addGraph();
    graph->setName(QString::fromStdString(term.key) + QString::fromUtf8(" × ") + number(term.weight));
    graph->setPen(QPen(termColor(static_cast<int>(k)), 1));
    for (int t = 0; t < steps; ++t) y[t] = term.weight * m_episode.termValues(static_cast<Eigen::Index>(k), t);
    graph->setData(x, y, true);
  }
  QCPGraph* rescored = m_plot->addGraph();
  rescored->setName(tr("re-scored reward"));
  rescored->setPen(QPen(QColor(200, 0, 200), 1.5, Qt::DashLine));
  rescored->setVisible(false);
  rescored->removeFromLegend();
  m_plot->xAxis->setRange(0, std::max(1, steps - 1));
  fitValueAxis();
  m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void ReplayPlayerWidget::fitValueAxis() {
  // The visible curves with a 5 % margin (a flat curve gets a unit-wide band).
  m_plot->yAxis->rescale(true);
  const QCPRange range = m_plot->yAxis->range();
  const double pad = range.size() > 1e-12 ? 0.05 * range.size() : 0.5;
  m_plot->yAxis->setRange(range.lower - pad, range.upper + pad);
}

QDoubleSpinBox* ReplayPlayerWidget::weightBox(const QString& key) const {
  for (std::size_t k = 0; k < m_weightBoxes.size() && k < m_episode.header.terms.size(); ++k)
    if (QString::fromStdString(m_episode.header.terms[k].key) == key) return m_weightBoxes[k];
  return nullptr;
}

bool ReplayPlayerWidget::setWeight(const QString& key, double weight) {
  QDoubleSpinBox* box = weightBox(key);
  if (!box) return false;
  box->setValue(weight);
  onWeightEdited();
  return true;
}

void ReplayPlayerWidget::resetWeights() {
  for (std::size_t k = 0; k < m_weightBoxes.size(); ++k) {
    const QSignalBlocker block(m_weightBoxes[k]);
    m_weightBoxes[k]->setValue(m_episode.header.terms[k].weight);
  }
  onWeightEdited();
}

void ReplayPlayerWidget::onWeightEdited() {
  if (!m_loaded) return;
  // Re-score with the boxes' weights and show the new per-step reward when it differs.
  Eigen::VectorXd weights(static_cast<Eigen::Index>(m_weightBoxes.size()));
  bool differs = false;
  for (std::size_t k = 0; k < m_weightBoxes.size(); ++k) {
    weights[static_cast<Eigen::Index>(k)] = m_weightBoxes[k]->value();
    differs = differs || m_weightBoxes[k]->value() != m_episode.header.terms[k].weight;
  }
  m_rescore = core::rescoreEpisode(m_episode, weights);
  m_weightsEdited = differs;
  if (m_plot->graphCount() > 0) {
    QCPGraph* rescored = m_plot->graph(m_plot->graphCount() - 1);
    QVector<double> x(m_episode.steps()), y(m_episode.steps());
    for (int t = 0; t < m_episode.steps(); ++t) {
      x[t] = t;
      y[t] = m_rescore.rewards[t];
    }
    rescored->setData(x, y, true);
    rescored->setVisible(differs);
    if (differs)
      rescored->addToLegend();
    else
      rescored->removeFromLegend();
    fitValueAxis();
    m_plot->replot(QCustomPlot::rpQueuedReplot);
  }
  updateRescoreLabels();
  updateFrameViews();
  emit rescored(m_rescore.oldReturn, m_rescore.newReturn);
}

void ReplayPlayerWidget::updateRescoreLabels() {
  m_oldReturnLabel->setText(tr("Old return: %1").arg(number(m_rescore.oldReturn)));
  m_newReturnLabel->setText(tr("New return: %1").arg(number(m_rescore.newReturn)));
  const double change = m_rescore.newReturn - m_rescore.oldReturn;
  m_changeLabel->setText(tr("Change: %1%2").arg(change > 0 ? "+" : "", number(change)));
}

QString ReplayPlayerWidget::newReturnText() const { return m_newReturnLabel->text(); }

void ReplayPlayerWidget::setFrame(int frame) {
  if (!m_loaded) return;
  const int clamped = std::clamp(frame, 0, std::max(0, frameCount() - 1));
  const bool changed = clamped != m_frame;
  m_frame = clamped;
  updateFrameViews();
  if (changed) emit frameChanged(m_frame);
}

void ReplayPlayerWidget::stepForward() {
  pause();
  setFrame(m_frame + 1);
}

void ReplayPlayerWidget::stepBackward() {
  pause();
  setFrame(m_frame - 1);
}

void ReplayPlayerWidget::play() {
  if (!m_loaded || frameCount() == 0 || m_playing) return;
  if (m_frame >= frameCount() - 1) setFrame(0);
  m_playing = true;
  m_pendingSeconds = 0.0;
  m_clock.start();
  m_timer->start();
  m_playButton->setText(tr("Pause"));
  emit playingChanged(true);
}

void ReplayPlayerWidget::pause() {
  if (!m_playing) return;
  m_playing = false;
  m_timer->stop();
  m_playButton->setText(tr("Play"));
  emit playingChanged(false);
}

void ReplayPlayerWidget::togglePlay() {
  if (m_playing)
    pause();
  else
    play();
}

void ReplayPlayerWidget::setSpeed(double speed) {
  m_speed = std::clamp(std::isfinite(speed) ? speed : 1.0, kMinSpeed, kMaxSpeed);
  const QSignalBlocker block(m_speedBox);
  m_speedBox->setValue(m_speed);
}

double ReplayPlayerWidget::framesPerSecond() const {
  const double dt = m_loaded ? m_episode.header.timeStepSeconds : 0.02;
  return m_speed / dt;
}

void ReplayPlayerWidget::onTick() {
  // Wall time × speed, in whole recorded steps; the remainder carries to the next tick.
  m_pendingSeconds += m_clock.restart() / 1000.0 * m_speed;
  const double dt = m_episode.header.timeStepSeconds;
  const auto frames = static_cast<int>(std::floor(m_pendingSeconds / dt));
  if (frames <= 0) return;
  m_pendingSeconds -= frames * dt;
  const int last = frameCount() - 1;
  setFrame(std::min(last, m_frame + frames));
  if (m_frame >= last) pause();
}

QString ReplayPlayerWidget::overlayText() const {
  if (!m_loaded) return tr("No replay loaded");
  if (frameCount() == 0) return tr("The episode has no steps");
  const core::ReplayHeader& h = m_episode.header;
  const int t = m_frame;
  QStringList lines;
  lines
      << tr("step %1 / %2   t = %3 s").arg(t + 1).arg(frameCount()).arg(QString::number(t * h.timeStepSeconds, 'f', 2));
  QStringList action;
  for (Eigen::Index i = 0; i < m_episode.actions.rows(); ++i) action << number(m_episode.actions(i, t));
  lines << tr("action: [%1]").arg(action.join(", "));
  lines << tr("reward: %1").arg(number(m_episode.rewards[t]));
  for (std::size_t k = 0; k < h.terms.size(); ++k) {
    const double value = m_episode.termValues(static_cast<Eigen::Index>(k), t);
    lines << tr("  %1: %2 (× %3 = %4)")
                 .arg(QString::fromStdString(h.terms[k].key), number(value), number(h.terms[k].weight),
                      number(value * h.terms[k].weight));
  }
  if (m_weightsEdited && m_rescore.rewards.size() == frameCount())
    lines << tr("re-scored reward: %1").arg(number(m_rescore.rewards[t]));
  return lines.join('\n');
}

void ReplayPlayerWidget::updateFrameViews() {
  // Poses, overlay, slider, counter and plot cursor all follow m_frame.
  if (m_loaded && frameCount() > 0) {
    m_episode.poseSnapshot(m_frame, m_snapshot);
    m_viewport->setPoses(m_snapshot);
    // What the agent's cameras saw at this step, in sync with the poses.
    if (!m_episode.cameras.empty()) {
      m_episode.cameraFrames(m_frame, m_cameraFrames);
      m_cameraView->setFrames(m_cameraFrames);
    }
  }
  m_overlay->setText(overlayText());
  placeOverlay();
  {
    const QSignalBlocker block(m_timeline);
    m_timeline->setValue(m_frame);
  }
  m_frameLabel->setText(m_loaded ? tr("frame %1 / %2").arg(frameCount() == 0 ? 0 : m_frame + 1).arg(frameCount())
                                 : QString());
  for (QWidget* w : std::initializer_list<QWidget*>{m_playButton, m_backButton, m_forwardButton, m_startButton,
                                                    m_endButton, m_timeline})
    w->setEnabled(m_loaded && frameCount() > 0);
  m_cursor->point1->setCoords(m_frame, 0.0);
  m_cursor->point2->setCoords(m_frame, 1.0);
  m_plot->replot(QCustomPlot::rpQueuedReplot);
}

double ReplayPlayerWidget::plotCursorFrame() const { return m_cursor->point1->coords().x(); }

void ReplayPlayerWidget::placeOverlay() {
  m_overlay->adjustSize();
  m_overlay->move(8, 8);
  m_overlay->raise();
}

void ReplayPlayerWidget::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  placeOverlay();
}

}  // namespace dojo::widgets

namespace dojo::widgets {

void ReplayPlayerWidget::keyPressEvent(QKeyEvent* event) {
  switch (event->key()) {
    case Qt::Key_Space:
      togglePlay();
      break;
    case Qt::Key_Left:
      stepBackward();
      break;
    case Qt::Key_Right:
      stepForward();
      break;
    case Qt::Key_Home:
      pause();
      setFrame(0);
      break;
    case Qt::Key_End:
      pause();
      setFrame(frameCount() - 1);
      break;
    default:
      QWidget::keyPressEvent(event);
      return;
  }
  event->accept();
}

}  // namespace dojo::widgets
