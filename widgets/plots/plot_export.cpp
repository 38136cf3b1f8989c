#include "widgets/plots/plot_export.h"

#include <qcustomplot.h>
#include <QFileInfo>
#include <QSaveFile>
#include <QSvgGenerator>

#include <charconv>
#include <cmath>

#include "widgets/plots/ema_smoother.h"
#include "widgets/plots/metric_series_model.h"

namespace dojo::widgets {

namespace {

// Appends the shortest text that reads back as exactly v ("nan", "inf", "-inf" for non-finite).
void appendNumber(QByteArray& out, double v) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), v);
  out.append(buffer, static_cast<qsizetype>(result.ptr - buffer));
}

// Appends a text field, quoted when needed.
void appendField(QByteArray& out, const QString& text) { out.append(csvField(text).toUtf8()); }

// Buffers CSV text and writes it atomically; flushes every few MB to bound memory.
class CsvWriter {
 public:
  explicit CsvWriter(const QString& path) : m_file(path) {}
  bool open(QString* error) {
    if (m_file.open(QIODevice::WriteOnly)) return true;
    if (error) *error = QStringLiteral("%1: %2").arg(m_file.fileName(), m_file.errorString());
    return false;
  }
  QByteArray& buffer() { return m_buffer; }
  void endRow() {
    m_buffer.append('\n');
    if (m_buffer.size() > (4 << 20)) flush();
  }
  bool commit(QString* error) {
    flush();
    if (m_ok && m_file.commit()) return true;
    if (error) *error = QStringLiteral("%1: %2").arg(m_file.fileName(), m_file.errorString());
    return false;
  }

 private:
  void flush() {
    if (m_file.write(m_buffer) != m_buffer.size()) m_ok = false;
    m_buffer.clear();
  }
  QSaveFile m_file;
  QByteArray m_buffer;
  bool m_ok = true;
};

// Reports a failed image export.
bool imageFailed(const QString& path, QString* error) {
  if (error) *error = QStringLiteral("%1: could not write the image").arg(path);
  return false;
}

}  // namespace

QString imageFormatSuffix(ImageFormat format) {
  switch (format) {
    case ImageFormat::Pdf:
      return QStringLiteral("pdf");
    case ImageFormat::Svg:
      return QStringLiteral("svg");
    case ImageFormat::Png:
      break;
  }
  return QStringLiteral("png");
}

QString csvField(const QString& text) {
  const bool needsQuotes = text.contains(QLatin1Char(',')) || text.contains(QLatin1Char('"')) ||
                           text.contains(QLatin1Char('\n')) || text.contains(QLatin1Char('\r'));
  if (!needsQuotes) return text;
  QString quoted = text;
  quoted.replace(QLatin1String("\""), QLatin1String("\"\""));
  return QLatin1Char('"') + quoted + QLatin1Char('"');
}

bool saveCustomPlotImage(QCustomPlot* plot, const QString& path, ImageFormat format, int width, int height,
                         QString* error) {
  if (!plot || width <= 0 || height <= 0) return imageFailed(path, error);
  switch (format) {
    case ImageFormat::Png:
      return plot->savePng(path, width, height) || imageFailed(path, error);
    case ImageFormat::Pdf:
      return plot->savePdf(path, width, height) || imageFailed(path, error);
    case ImageFormat::Svg: {
      // QCustomPlot has no SVG writer: paint the plot with a vector-mode QCPPainter on a QSvgGenerator.
      QSvgGenerator generator;
      generator.setFileName(path);
      generator.setSize(QSize(width, height));
      generator.setViewBox(QRect(0, 0, width, height));
      generator.setResolution(96);  // the PNG export's resolution, so fonts come out the same size
      generator.setTitle(QFileInfo(path).completeBaseName());
      generator.setDescription(QStringLiteral("RoboDojo plot"));
      QCPPainter painter;
      if (!painter.begin(&generator)) return imageFailed(path, error);
      painter.setMode(QCPPainter::pmVectorized);
      painter.setMode(QCPPainter::pmNoCaching);
      plot->toPainter(&painter, width, height);
      painter.end();
      return (QFileInfo(path).exists() && QFileInfo(path).size() > 0) || imageFailed(path, error);
    }
  }
  return imageFailed(path, error);
}

bool writePlotCsv(const MetricSeriesModel& model, const QString& key, double smoothing, const QString& path,
                  QString* error) {
  CsvWriter csv(path);
  if (!csv.open(error)) return false;
  QByteArray& out = csv.buffer();
  out.append("run,run_name,step,episode,wall_time,value,smoothed\n");

  // One block of rows per visible run, smoothed exactly as the plot draws it.
  for (const QString& runId : model.runIds()) {
    const RunInfo info = model.runInfo(runId);
    const MetricSeries* series = model.series(runId, key);
    if (!info.visible || !series) continue;
    const QByteArray runField = csvField(runId).toUtf8();
    const QByteArray nameField = csvField(info.displayName).toUtf8();
    EmaSmoother smoother(smoothing);
    for (std::size_t i = 0; i < series->size(); ++i) {
      const MetricPoint p = series->point(i);
      out.append(runField).append(',').append(nameField).append(',');
      appendNumber(out, p.step), out.append(',');
      appendNumber(out, p.episode), out.append(',');
      appendNumber(out, p.wallTime), out.append(',');
      appendNumber(out, p.value), out.append(',');
      appendNumber(out, smoother.push(p.value));
      csv.endRow();
    }
  }
  return csv.commit(error);
}

bool writeLongCsv(const MetricSeriesModel& model, const QString& path, QString* error) {
  CsvWriter csv(path);
  if (!csv.open(error)) return false;
  QByteArray& out = csv.buffer();
  out.append("run,key,step,episode,wall_time,value\n");

  // Every run, every key in display order, every point.
  for (const QString& runId : model.runIds()) {
    const QByteArray runField = csvField(runId).toUtf8();
    for (const QString& key : model.keysOfRun(runId)) {
      const MetricSeries* series = model.series(runId, key);
      const QByteArray keyField = csvField(key).toUtf8();
      for (std::size_t i = 0; i < series->size(); ++i) {
        const MetricPoint p = series->point(i);
        out.append(runField).append(',').append(keyField).append(',');
        appendNumber(out, p.step), out.append(',');
        appendNumber(out, p.episode), out.append(',');
        appendNumber(out, p.wallTime), out.append(',');
        appendNumber(out, p.value);
        csv.endRow();
      }
    }
  }
  return csv.commit(error);
}

bool writeEventsCsv(const MetricSeriesModel& model, const QString& path, QString* error) {
  CsvWriter csv(path);
  if (!csv.open(error)) return false;
  QByteArray& out = csv.buffer();
  out.append("run,step,wall_time,label,tooltip\n");
  for (const QString& runId : model.runIds()) {
    for (const EventMarker& e : model.events(runId)) {
      appendField(out, runId), out.append(',');
      appendNumber(out, e.step), out.append(',');
      appendNumber(out, e.wallTime), out.append(',');
      appendField(out, e.label), out.append(',');
      appendField(out, e.tooltip);
      csv.endRow();
    }
  }
  return csv.commit(error);
}

}  // namespace dojo::widgets
