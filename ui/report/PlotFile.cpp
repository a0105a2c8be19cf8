#include "report/PlotFile.h"

#include "io/AtomicWrite.h"
#include "report/CostMatrixPicture.h"
#include "report/Describe.h"

#include <QBuffer>
#include <QImage>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSvgGenerator>

#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <string>

namespace md::report {

std::optional<ImageFormat> imageFormatOf(const std::filesystem::path& path) {
  std::string s = path.extension().string();
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  if (s == ".png") return ImageFormat::Png;
  if (s == ".svg") return ImageFormat::Svg;
  if (s == ".pdf") return ImageFormat::Pdf;
  return std::nullopt;
}

void writePicture(const std::filesystem::path& path, const QSizeF& size, const PaintFunction& paint,
                  const QString& title) {
  const auto format = imageFormatOf(path);
  if (!format)
    throw std::invalid_argument(path.string() + ": choose a .png, .svg or .pdf file name");
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  bool ok = true;
  switch (*format) {
    case ImageFormat::Png: {
      // Twice the size in pixels: sharp when printed or put in a report.
      QImage img((size * 2).toSize(), QImage::Format_ARGB32_Premultiplied);
      img.fill(Qt::white);
      {
        QPainter p(&img);
        p.scale(2, 2);
        paint(p, size);
      }
      ok = img.save(&buffer, "PNG");
      break;
    }
    case ImageFormat::Svg: {
      QSvgGenerator svg;
      svg.setOutputDevice(&buffer);
      svg.setSize(size.toSize());
      svg.setViewBox(QRectF(QPointF(0, 0), size));
      svg.setTitle(title);
      svg.setDescription(QStringLiteral("MotionDiff"));
      QPainter p;
      ok = p.begin(&svg);
      if (ok) {
        paint(p, size);
        ok = p.end();
      }
      break;
    }
    case ImageFormat::Pdf: {
      QPdfWriter pdf(&buffer);
      // One page the picture's size, one unit a point.
      pdf.setResolution(72);
      pdf.setPageSize(QPageSize(size, QPageSize::Point, title, QPageSize::ExactMatch));
      pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
      pdf.setTitle(title);
      pdf.setCreator(QStringLiteral("MotionDiff"));
      QPainter p;
      ok = p.begin(&pdf);
      if (ok) {
        paint(p, size);
        ok = p.end();
      }
      break;
    }
  }
  buffer.close();
  if (!ok || bytes.isEmpty())
    throw std::runtime_error(path.string() + ": the picture could not be encoded");
  io::writeAtomically(path, std::string_view(bytes.constData(), static_cast<size_t>(bytes.size())));
}

void writePlot(const std::filesystem::path& path, const LinePlot& plot, const QSizeF& size) {
  writePicture(
      path, size,
      [&](QPainter& p, const QSizeF& s) { paintPlot(p, QRectF(QPointF(0, 0), s), plot); },
      plot.title);
}

void writeCostMatrix(const std::filesystem::path& path, const ReportInput& in) {
  requireComparison(in);
  const CostMatrixPicture picture(in.comparison);
  if (!picture.hasMatrix())
    throw std::runtime_error(path.string() + ": this comparison has no cost matrix to draw");
  CostMatrixPicture::Text text{QStringLiteral("Cost matrix and warping path"), pairLine(in),
                               dateLine(in)};
  CostMatrixPicture::Style style;
  style.font.setPixelSize(14);
  writePicture(
      path, kCostMatrixSize,
      [&](QPainter& p, const QSizeF& s) { picture.paint(p, s, text, style); }, text.title);
}

}  // namespace md::report
