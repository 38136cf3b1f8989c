#include "widgets/study/curve_plot_widget.h"

#include <qcustomplot.h>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QSaveFile>
#include <QVBoxLayout>

#include <cmath>

#include "widgets/plots/metric_series_model.h"

namespace dojo::widgets {

namespace {
// A CSV number: empty for NaN, else the shortest round-trip form.
QString csvNumber(double value) { return std::isfinite(value) ? QString::number(value, 'g', 12) : QString(); }

// QCustomPlot draws NaN values as gaps; copies a curve column into its vector type.
QVector<double> toVector(const std::vector<double>& values) { return QVector<double>(values.begin(), values.end()); }
}  // namespace

CurvePlotWidget::CurvePlotWidget(QWidget* parent) : QWidget(parent), m_plot(new QCustomPlot(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(m_plot);
  m_plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  m_plot->legend->setVisible(true);
  m_plot->legend->setFont(QFont(font().family(), 8));
  m_plot->setMinimumSize(320, 220);
  connect(m_plot, &QCustomPlot::mouseDoubleClick, this, [this] { fitAxes(); });
  rebuild();
}

void CurvePlotWidget::setCurves(const std::vector<CurveData>& curves) {
  m_curves = curves;
  rebuild();
}

void CurvePlotWidget::setVerticalLines(const std::vector<double>& xs) {
  m_lines = xs;
  rebuild();
}

void CurvePlotWidget::setAxisLabels(const QString& x, const QString& y) {
  m_plot->xAxis->setLabel(x);
  m_plot->yAxis->setLabel(y);
  m_plot->replot();
}

void CurvePlotWidget::setLogY(bool on) {
  m_logY = on;
  m_plot->yAxis->setScaleType(on ? QCPAxis::stLogarithmic : QCPAxis::stLinear);
  if (on)
    m_plot->yAxis->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
  else
    m_plot->yAxis->setTicker(QSharedPointer<QCPAxisTicker>(new QCPAxisTicker));
  fitAxes();
}

void CurvePlotWidget::setPlaceholder(const QString& text) {
  m_placeholder = text;
  rebuild();
}

void CurvePlotWidget::rebuild() {
  m_plot->clearGraphs();
  m_plot->clearItems();
  // Per curve: the band as a filled pair of invisible edge graphs, then the curve on top.
  for (std::size_t i = 0; i < m_curves.size(); ++i) {
    const CurveData& curve = m_curves[i];
    const QColor colour = defaultRunColour(static_cast<int>(i));
    const QVector<double> x = toVector(curve.x);
    if (curve.lo.size() == curve.y.size() && curve.hi.size() == curve.y.size() && !curve.y.empty()) {
      QCPGraph* lo = m_plot->addGraph();
      QCPGraph* hi = m_plot->addGraph();
      lo->setData(x, toVector(curve.lo), true);
      hi->setData(x, toVector(curve.hi), true);
      QColor fill = colour;
      fill.setAlpha(50);
      lo->setPen(Qt::NoPen);
      hi->setPen(Qt::NoPen);
      hi->setBrush(fill);
      hi->setChannelFillGraph(lo);
      lo->removeFromLegend();
      hi->removeFromLegend();
    }
    QCPGraph* graph = m_plot->addGraph();
    graph->setData(x, toVector(curve.y), true);
    graph->setPen(QPen(colour, 2.0));
    graph->setName(curve.name);
  }
  // Dashed vertical marker lines across the whole axis rect.
  for (double xLine : m_lines) {
    auto* line = new QCPItemStraightLine(m_plot);
    line->point1->setCoords(xLine, 0.0);
    line->point2->setCoords(xLine, 1.0);
    line->setPen(QPen(QColor(90, 90, 90), 1.0, Qt::DashLine));
  }
  // The placeholder when nothing is plotted.
  if (m_curves.empty() && !m_placeholder.isEmpty()) {
    auto* text = new QCPItemText(m_plot);
    text->position->setType(QCPItemPosition::ptAxisRectRatio);
    text->position->setCoords(0.5, 0.5);
    text->setText(m_placeholder);
    text->setColor(QColor(120, 120, 120));
  }
  m_plot->legend->setVisible(!m_curves.empty());
  fitAxes();
}

void CurvePlotWidget::fitAxes() {
  bool found = false;
  m_plot->rescaleAxes(true);
  for (int i = 0; i < m_plot->graphCount(); ++i) found = found || !m_plot->graph(i)->data()->isEmpty();
  if (!found) {
    m_plot->xAxis->setRange(0, 1);
    m_plot->yAxis->setRange(m_logY ? 1 : 0, m_logY ? 10 : 1);
  }
  // The marker lines stay inside the x range.
  for (double xLine : m_lines)
    if (xLine > m_plot->xAxis->range().upper) m_plot->xAxis->setRangeUpper(xLine);
  m_plot->replot();
}

QString CurvePlotWidget::csvText() const {
  QString out = QStringLiteral("curve,x,y,lo,hi\n");
  for (const CurveData& curve : m_curves) {
    const bool band = curve.lo.size() == curve.y.size() && curve.hi.size() == curve.y.size();
    const QString name = csvField(curve.name);
    for (std::size_t i = 0; i < curve.x.size() && i < curve.y.size(); ++i) {
      out += name + ',' + csvNumber(curve.x[i]) + ',' + csvNumber(curve.y[i]) + ',';
      out += (band ? csvNumber(curve.lo[i]) : QString()) + ',' + (band ? csvNumber(curve.hi[i]) : QString()) + '\n';
    }
  }
  return out;
}

bool CurvePlotWidget::saveCsv(const QString& path, QString* error) const {
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly) || file.write(csvText().toUtf8()) < 0 || !file.commit()) {
    if (error) *error = path + ": cannot write (" + file.errorString() + ")";
    return false;
  }
  return true;
}

bool CurvePlotWidget::saveImage(const QString& path, ImageFormat format, int width, int height, QString* error) {
  return saveCustomPlotImage(m_plot, path, format, width, height, error);
}

void CurvePlotWidget::exportInteractively() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Export plot"), QString(),
                                                    tr("PNG (*.png);;PDF (*.pdf);;SVG (*.svg);;CSV (*.csv)"));
  if (path.isEmpty()) return;
  const QString suffix = QFileInfo(path).suffix().toLower();
  QString error;
  bool ok = false;
  if (suffix == "csv")
    ok = saveCsv(path, &error);
  else if (suffix == "pdf")
    ok = saveImage(path, ImageFormat::Pdf, 900, 560, &error);
  else if (suffix == "svg")
    ok = saveImage(path, ImageFormat::Svg, 900, 560, &error);
  else
    ok = saveImage(suffix == "png" ? path : path + ".png", ImageFormat::Png, 900, 560, &error);
  if (!ok) QMessageBox::warning(this, tr("Export plot"), error);
}

}  // namespace dojo::widgets
