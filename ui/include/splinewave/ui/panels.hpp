// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The studio's dockable panels (issue 5, "Window"). Each settings panel shows a part of the
/// Project (load) and writes its widgets back into one (store); it emits edited() whenever the
/// user changes something, never while load() runs. Dataset and Statistics only display.
#include "splinewave/compress/compressor.hpp"
#include "splinewave/grid/grid.hpp"
#include "splinewave/ui/project.hpp"

#include <QWidget>

#include <array>
#include <optional>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSlider;
class QSpinBox;
class QChartView;
class QLineSeries;
class QValueAxis;

namespace splinewave::ui {

/// Common base: the edited() signal and the guard that keeps load() from emitting it.
class SettingsPanel : public QWidget {
  Q_OBJECT

public:
  using QWidget::QWidget;
  /// Shows \p project's settings.
  void load(const Project& project) {
    m_loading = true;
    doLoad(project);
    m_loading = false;
  }
  /// Writes the widgets into \p project.
  virtual void store(Project& project) const = 0;

signals:
  /// The user changed a setting.
  void edited();

protected:
  virtual void doLoad(const Project& project) = 0;
  /// Connect widget change signals here.
  void changed() {
    if (!m_loading) emit edited();
  }

private:
  bool m_loading = false;
};

/// Dataset: file, dims, spacing, value range, no-data count.
class DatasetPanel : public QWidget {
  Q_OBJECT
public:
  explicit DatasetPanel(QWidget* parent = nullptr);
  /// Shows \p grid (null: none) read from \p path.
  void setDataset(const grid::Grid* grid, const QString& path);
  /// The text shown (tests).
  QString text() const;

private:
  QLabel* m_label = nullptr;
};

/// Compression: order, levels, oracle, target (keep % / L2 / PSNR), quantisation bits, local
/// oracle; the falloff of new ellipses and the width of new polylines; Compress, progress, Cancel.
class CompressionPanel : public SettingsPanel {
  Q_OBJECT
public:
  explicit CompressionPanel(QWidget* parent = nullptr);
  void store(Project& project) const override;
  /// Shows a busy progress bar and enables Cancel while \p busy.
  void setBusy(bool busy);
  double newConstraintWidth() const;
  double newRegionFalloff() const;

signals:
  void compressRequested();
  void cancelRequested();
  /// The width / falloff spin boxes changed (they also apply to the selected polyline / ellipse).
  void constraintWidthChanged(double width);
  void regionFalloffChanged(double falloff);

protected:
  void doLoad(const Project& project) override;

private:
  QSpinBox* m_order;
  QSpinBox* m_levels;
  QComboBox* m_oracle;
  QComboBox* m_target;
  QDoubleSpinBox* m_targetValue;
  QSpinBox* m_quantBits;
  QComboBox* m_coder;
  QCheckBox* m_localOracle;
  QDoubleSpinBox* m_width;
  QDoubleSpinBox* m_falloff;
  QPushButton* m_compress;
  QPushButton* m_cancel;
  QProgressBar* m_progress;
};

/// Reconstruction: ε0, progressive, triangulation.
class ReconstructionPanel : public SettingsPanel {
  Q_OBJECT
public:
  explicit ReconstructionPanel(QWidget* parent = nullptr);
  void store(Project& project) const override;
  /// A note under the controls (e.g. what is not available yet).
  void setNote(const QString& note);

protected:
  void doLoad(const Project& project) override;

private:
  QDoubleSpinBox* m_epsilon;
  QCheckBox* m_progressive;
  QComboBox* m_triangulation;
  QSpinBox* m_maxTriangles;
  QDoubleSpinBox* m_epsilonAbs;
  QCheckBox* m_simplify;
  QComboBox* m_splitTest;
  QComboBox* m_mesher;
  QComboBox* m_tets;
  QCheckBox* m_keepNoData;
  QLabel* m_note;
};

/// Implicit: isovalues, method, interior / exterior; for volumes the interior volume as shrunken
/// tetrahedra and its clip plane (axis and a slider).
class ImplicitPanel : public SettingsPanel {
  Q_OBJECT
public:
  explicit ImplicitPanel(QWidget* parent = nullptr);
  void store(Project& project) const override;
  void setNote(const QString& note);

protected:
  void doLoad(const Project& project) override;

private:
  QLineEdit* m_isovalues;
  QComboBox* m_method;
  QComboBox* m_side;
  QDoubleSpinBox* m_surfaceTolerance;
  QCheckBox* m_interior;
  QCheckBox* m_exterior;
  QCheckBox* m_volume;
  QCheckBox* m_compare;
  QComboBox* m_clipAxis;
  QSlider* m_clip;
  QLabel* m_note;
};

/// Slice: for volumes, the axis (x / y / z) and index (a slider) of the orthogonal slice shown
/// while the volume itself is shown (no isovalue).
class SlicePanel : public SettingsPanel {
  Q_OBJECT
public:
  explicit SlicePanel(QWidget* parent = nullptr);
  void store(Project& project) const override;
  /// The dataset's dims: sets the slider's range (disabled unless 3-D). Call load() after.
  void setDims(const std::vector<std::size_t>& dims);

protected:
  void doLoad(const Project& project) override;

private:
  /// Range and label for the axis chosen; the slider at \p index (−1: the middle).
  void showIndex(int index);
  std::vector<std::size_t> m_dims;
  QComboBox* m_axis;
  QSlider* m_index;
  QCheckBox* m_withSurface;
  QLabel* m_label;
};

/// Stream: play, pause, step one channel, reset; bandwidth; bytes and channels received.
class StreamPanel : public SettingsPanel {
  Q_OBJECT
public:
  explicit StreamPanel(QWidget* parent = nullptr);
  void store(Project& project) const override;
  /// Shows the playback state.
  void setProgress(quint64 bytes, quint64 total, int channels, int channelCount, bool playing);
  /// Shows a real network read (bytes and bytes/s from \p source, still \p receiving or not);
  /// the simulated-playback buttons are disabled.
  void setNetworkProgress(quint64 bytes, quint64 total, int channels, int channelCount, double bytesPerSecond,
                          const QString& source, bool receiving);

signals:
  void playRequested();
  void pauseRequested();
  void stepRequested();
  void resetRequested();

protected:
  void doLoad(const Project& project) override;

private:
  QPushButton* m_play;
  QPushButton* m_pause;
  QPushButton* m_step;
  QPushButton* m_reset;
  QDoubleSpinBox* m_bandwidth;
  QLabel* m_received;
};

/// Statistics: ratio, bits per value, PSNR, RMSE, max error, triangle counts, timings, and a
/// Qt Charts plot of PSNR and triangle count against bytes received.
class StatisticsPanel : public QWidget {
  Q_OBJECT
public:
  explicit StatisticsPanel(QWidget* parent = nullptr);
  /// Shows the report of the last compression.
  void setReport(const compress::CompressReport& report, double elapsedMs);
  /// Shows the state of the reconstruction shown.
  void setReconstruction(int channels, double psnr, std::size_t triangles);
  /// Shows the triangle counts of the B-spline, linear and marching-cubes isosurfaces compared
  /// side by side; nullopt hides them.
  void setMethodTriangles(const std::optional<std::array<std::size_t, 3>>& triangles);
  /// Forgets the plotted points.
  void clearPlot();
  /// Adds one point per series (PSNR in dB; triangles, 0 if none).
  void addPoint(quint64 bytes, double psnr, std::size_t triangles);
  /// Number of points plotted.
  int pointCount() const;
  /// The plotted PSNR values and triangle counts (tests).
  QList<QPointF> psnrPoints() const;
  QList<QPointF> trianglePoints() const;
  /// The statistics text (tests).
  QString text() const;

private:
  QLabel* m_report;
  QLabel* m_current;
  QLabel* m_methods;
  QChartView* m_chart;
  QLineSeries* m_psnr;
  QLineSeries* m_triangles;
  QValueAxis* m_x;
  QValueAxis* m_yPsnr;
  QValueAxis* m_yTriangles;
};

} // namespace splinewave::ui
