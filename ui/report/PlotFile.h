// Pictures as files: PNG (twice the logical size in pixels, sharp in print),
// SVG and PDF (vector, the page the picture's size), chosen by the file's
// suffix and written atomically with a new file's normal permissions.
#pragma once

#include "report/LinePlot.h"
#include "report/ReportInput.h"

#include <QSizeF>

#include <filesystem>
#include <functional>
#include <optional>

class QPainter;

namespace md::report {

enum class ImageFormat { Png, Svg, Pdf };
// By suffix (case-insensitive); nullopt for any other.
std::optional<ImageFormat> imageFormatOf(const std::filesystem::path& path);

// The logical size plots and the cost matrix are drawn at.
inline constexpr QSizeF kPlotSize{1000, 540};
inline constexpr QSizeF kCostMatrixSize{900, 760};

using PaintFunction = std::function<void(QPainter&, const QSizeF&)>;
// Throws std::invalid_argument for an unknown suffix, std::runtime_error
// naming the file when it cannot be written.
void writePicture(const std::filesystem::path& path, const QSizeF& size, const PaintFunction& paint,
                  const QString& title);
void writePlot(const std::filesystem::path& path, const LinePlot& plot,
               const QSizeF& size = kPlotSize);
// The cost matrix with the path, titled for the pair.
void writeCostMatrix(const std::filesystem::path& path, const ReportInput& in);

}  // namespace md::report
