#pragma once

#include <QString>

class QCustomPlot;

namespace dojo::widgets {

class MetricSeriesModel;

/// Image formats a plot can be exported to.
enum class ImageFormat { Png, Pdf, Svg };

/// File suffix of a format without the dot: "png", "pdf", "svg".
QString imageFormatSuffix(ImageFormat format);

/// Renders a plot at width × height pixels (points for PDF) into a PNG, PDF or SVG file.
/// Returns false (and sets *error when given) if the file could not be written.
bool saveCustomPlotImage(QCustomPlot* plot, const QString& path, ImageFormat format, int width, int height,
                         QString* error = nullptr);

/// Writes one plot's data as CSV: header `run,run_name,step,episode,wall_time,value,smoothed`,
/// one row per point of every visible run logging `key`, `smoothed` being the debiased EMA with
/// the given weight. Atomic (temp file + rename). Returns false and sets *error on failure.
bool writePlotCsv(const MetricSeriesModel& model, const QString& key, double smoothing, const QString& path,
                  QString* error = nullptr);

/// Writes every series of every run in long format: header `run,key,step,episode,wall_time,value`.
bool writeLongCsv(const MetricSeriesModel& model, const QString& path, QString* error = nullptr);

/// Writes every event marker: header `run,step,wall_time,label,tooltip`.
bool writeEventsCsv(const MetricSeriesModel& model, const QString& path, QString* error = nullptr);

/// Quotes a CSV field when it holds a comma, quote or line break (RFC 4180).
QString csvField(const QString& text);

}  // namespace dojo::widgets
