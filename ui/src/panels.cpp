// SPDX-License-Identifier: AGPL-3.0-or-later
// The dockable panels: Dataset, Compression, Reconstruction, Implicit, Stream, Statistics.
#include "splinewave/ui/panels.hpp"

#include "splinewave/app/settings.hpp"

#include "splinewave/ui/grid_geometry.hpp"

#include <QChart>
#include <QChartView>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLineSeries>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QValueAxis>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace splinewave::ui {

namespace {

QString number(double v) { return QString::number(v, 'g', 6); }

QComboBox* combo(QWidget* parent, const QList<std::pair<QString, QString>>& items) {
  auto* box = new QComboBox(parent);
  for (const auto& [label, key] : items) box->addItem(label, key);
  return box;
}

void selectData(QComboBox* box, const QString& key) {
  const int i = box->findData(key);
  if (i >= 0) box->setCurrentIndex(i);
}

/// Names \p w after the schema setting \p name of \p group (the widget is found by that name),
/// gives it the schema's help as tooltip, and a spin box the schema's range.
template <class W> W* schemaWidget(W* w, std::string_view group, const char* name) {
  const app::SettingSpec& spec = app::settingSpec(group, name);
  w->setObjectName(QString::fromStdString(spec.name));
  w->setToolTip(QString::fromStdString(spec.help));
  if constexpr (std::is_same_v<W, QSpinBox>)
    w->setRange(int(std::max(spec.min, -1e9)), int(std::min(spec.max, 1e9)));
  if constexpr (std::is_same_v<W, QDoubleSpinBox>)
    w->setRange(std::max(spec.min, -1e12), std::min(spec.max, 1e12));
  return w;
}

QLabel* wrapLabel(QWidget* parent) {
  auto* label = new QLabel(parent);
  label->setWordWrap(true);
  label->setTextInteractionFlags(Qt::TextSelectableByMouse);
  label->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  return label;
}

} // namespace

// ---- Dataset ----------------------------------------------------------------------------

DatasetPanel::DatasetPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  m_label = wrapLabel(this);
  layout->addWidget(m_label);
  layout->addStretch();
  setDataset(nullptr, {});
}

void DatasetPanel::setDataset(const grid::Grid* g, const QString& path) {
  if (!g) {
    m_label->setText(tr("No dataset. File ▸ Open…"));
    return;
  }
  QStringList dims, spacing;
  for (std::size_t d : g->dims) dims << QString::number(d);
  for (std::size_t a = 0; a < g->dims.size(); ++a) spacing << number(displaySpacing(*g, a));
  const auto [low, high] = g->valueRange();
  m_label->setText(tr("<b>%1</b><br>%2<br><br>dims: %3<br>spacing: %4<br>values: %5 … %6<br>"
                      "type: %7<br>no-data samples: %8")
                       .arg(QFileInfo(path).fileName().toHtmlEscaped(), path.toHtmlEscaped(),
                            dims.join(" × "), spacing.join(", "), number(low), number(high),
                            grid::valueTypeName(g->sourceType))
                       .arg(g->noDataCount()));
}

QString DatasetPanel::text() const { return m_label->text(); }

// ---- Compression ------------------------------------------------------------------------

CompressionPanel::CompressionPanel(QWidget* parent) : SettingsPanel(parent) {
  auto* form = new QFormLayout(this);
  const auto C = app::kCompression;
  m_order = schemaWidget(new QSpinBox(this), C, "order");
  m_levels = schemaWidget(new QSpinBox(this), C, "levels");
  m_levels->setSpecialValueText(tr("auto"));
  m_oracle = schemaWidget(combo(this, {{tr("greedy L2"), "greedy"}, {tr("magnitude"), "magnitude"}, {tr("none"), "none"}}),
                          C, "oracle");
  m_target = schemaWidget(combo(this, {{tr("keep fraction"), "keep"},
                                       {tr("keep count"), "count"},
                                       {tr("L2 error bound"), "l2_error"},
                                       {tr("target PSNR (dB)"), "psnr"},
                                       {tr("bits per value"), "bpp"},
                                       {tr("keep all"), "all"}}),
                          C, "target");
  m_targetValue = schemaWidget(new QDoubleSpinBox(this), C, "target_value");
  m_targetValue->setDecimals(4);
  m_targetValue->setSingleStep(0.01);
  m_quantBits = schemaWidget(new QSpinBox(this), C, "bits");
  m_quantBits->setSpecialValueText(tr("auto"));
  m_coder = schemaWidget(combo(this, {{tr("auto (bitplane for a PSNR target)"), "auto"}, {tr("context (arithmetic)"), "context"},
                                          {tr("paper (§3.2 Huffman)"), "paper"}, {tr("bitplane (embedded)"), "bitplane"}}),
                         C, "coder");
  m_localOracle = schemaWidget(new QCheckBox(tr("use the ellipses (electronic magnifying glass)"), this), C, "local_oracle");
  m_width = new QDoubleSpinBox(this);
  m_width->setRange(0, 1000);
  m_width->setValue(2.0);
  m_width->setSuffix(tr(" samples"));
  m_falloff = new QDoubleSpinBox(this);
  m_falloff->setRange(0, 1000);
  m_falloff->setValue(4.0);
  m_falloff->setSuffix(tr(" samples"));
  form->addRow(tr("B-spline order"), m_order);
  form->addRow(tr("Levels"), m_levels);
  form->addRow(tr("Oracle"), m_oracle);
  form->addRow(tr("Target"), m_target);
  form->addRow(tr("Target value"), m_targetValue);
  form->addRow(tr("Quantisation bits"), m_quantBits);
  form->addRow(tr("Entropy coder"), m_coder);
  form->addRow(tr("Local oracle"), m_localOracle);
  form->addRow(tr("Polyline width"), m_width);
  form->addRow(tr("Ellipse falloff"), m_falloff);
  auto* buttons = new QHBoxLayout;
  m_compress = new QPushButton(tr("Compress"), this);
  m_cancel = new QPushButton(tr("Cancel"), this);
  m_cancel->setEnabled(false);
  buttons->addWidget(m_compress);
  buttons->addWidget(m_cancel);
  form->addRow(buttons);
  m_progress = new QProgressBar(this);
  m_progress->setRange(0, 1);
  m_progress->setValue(0);
  m_progress->setTextVisible(false);
  form->addRow(m_progress);

  for (QSpinBox* box : {m_order, m_levels, m_quantBits})
    connect(box, &QSpinBox::valueChanged, this, &CompressionPanel::changed);
  connect(m_targetValue, &QDoubleSpinBox::valueChanged, this, &CompressionPanel::changed);
  // A new kind of target starts from its default value (45 dB is no kept fraction); connected
  // before changed() so the one edit carries both.
  connect(m_target, &QComboBox::currentIndexChanged, this, [this] {
    const QSignalBlocker block(m_targetValue);
    m_targetValue->setValue(defaultTargetValue(m_target->currentData().toString()));
  });
  for (QComboBox* box : {m_oracle, m_target, m_coder})
    connect(box, &QComboBox::currentIndexChanged, this, &CompressionPanel::changed);
  connect(m_localOracle, &QCheckBox::toggled, this, &CompressionPanel::changed);
  connect(m_compress, &QPushButton::clicked, this, &CompressionPanel::compressRequested);
  connect(m_cancel, &QPushButton::clicked, this, &CompressionPanel::cancelRequested);
  connect(m_width, &QDoubleSpinBox::valueChanged, this, &CompressionPanel::constraintWidthChanged);
  connect(m_falloff, &QDoubleSpinBox::valueChanged, this, &CompressionPanel::regionFalloffChanged);
}

void CompressionPanel::doLoad(const Project& p) {
  const CompressionOptions& c = p.compression;
  m_order->setValue(c.order);
  m_levels->setValue(c.levels);
  selectData(m_oracle, c.oracle);
  selectData(m_target, c.target);
  m_targetValue->setValue(c.targetValue);
  m_quantBits->setValue(c.quantBits);
  selectData(m_coder, c.coder);
  m_localOracle->setChecked(c.localOracle);
}

void CompressionPanel::store(Project& p) const {
  CompressionOptions& c = p.compression;
  c.order = m_order->value();
  c.levels = m_levels->value();
  c.oracle = m_oracle->currentData().toString();
  c.target = m_target->currentData().toString();
  c.targetValue = m_targetValue->value();
  c.quantBits = m_quantBits->value();
  c.coder = m_coder->currentData().toString();
  c.localOracle = m_localOracle->isChecked();
}

void CompressionPanel::setBusy(bool busy) {
  m_progress->setRange(0, busy ? 0 : 1); // 0..0: Qt's busy indicator
  m_progress->setValue(busy ? 0 : 1);
  m_cancel->setEnabled(busy);
}

double CompressionPanel::newConstraintWidth() const { return m_width->value(); }
double CompressionPanel::newRegionFalloff() const { return m_falloff->value(); }

// ---- Reconstruction ---------------------------------------------------------------------

ReconstructionPanel::ReconstructionPanel(QWidget* parent) : SettingsPanel(parent) {
  auto* form = new QFormLayout(this);
  const auto R = app::kReconstruction;
  m_epsilon = schemaWidget(new QDoubleSpinBox(this), R, "epsilon_rel");
  m_epsilon->setDecimals(5);
  m_epsilon->setRange(0, 1);
  m_epsilon->setSingleStep(0.001);
  m_epsilon->setToolTip(tr("ε0 of eq. (9), as a fraction of the value range"));
  m_progressive = schemaWidget(new QCheckBox(tr("refine per arriving channel"), this), R, "progressive");
  m_triangulation = schemaWidget(combo(this, {{tr("adaptive (quadtree)"), "adaptive"}, {tr("every sample"), "full"}}), R,
                                 "triangulation");
  m_epsilonAbs = schemaWidget(new QDoubleSpinBox(this), R, "epsilon");
  m_epsilonAbs->setDecimals(4);
  m_epsilonAbs->setRange(0, 1e12);
  m_epsilonAbs->setSpecialValueText(tr("none (use ε0)"));
  m_maxTriangles = schemaWidget(new QSpinBox(this), R, "max_triangles");
  m_maxTriangles->setRange(0, 100000000);
  m_maxTriangles->setSpecialValueText(tr("none (use ε0)"));
  m_simplify = schemaWidget(new QCheckBox(tr("remove vertices within ε (one shot)"), this), R, "simplify");
  m_mesher = schemaWidget(combo(this, {{tr("greedy (worst sample first)"), "greedy"}, {tr("quadtree (paper §4.2)"), "quadtree"}}),
                          R, "mesher");
  m_splitTest = schemaWidget(combo(this, {{tr("every sample"), "all"}, {tr("paper (next-level vertices)"), "paper"}}), R,
                             "split_test");
  m_tets = schemaWidget(combo(this, {{tr("octree cell split"), "octree"}, {tr("TetGen (Delaunay)"), "tetgen"}}), R, "tets");
  m_keepNoData = schemaWidget(new QCheckBox(tr("keep triangles on no-data"), this), R, "keep_no_data");
  m_note = wrapLabel(this);
  form->addRow(tr("ε0 (fraction of range)"), m_epsilon);
  form->addRow(tr("ε (data units)"), m_epsilonAbs);
  form->addRow(tr("Triangle budget"), m_maxTriangles);
  form->addRow(tr("Progressive"), m_progressive);
  form->addRow(tr("Triangulation"), m_triangulation);
  form->addRow(tr("Mesher (one shot)"), m_mesher);
  form->addRow(tr("Simplify"), m_simplify);
  form->addRow(tr("Split test"), m_splitTest);
  form->addRow(tr("Tetrahedra"), m_tets);
  form->addRow(tr("No-data"), m_keepNoData);
  form->addRow(m_note);
  connect(m_maxTriangles, &QSpinBox::valueChanged, this, &ReconstructionPanel::changed);
  connect(m_epsilonAbs, &QDoubleSpinBox::valueChanged, this, &ReconstructionPanel::changed);
  for (QCheckBox* box : {m_simplify, m_keepNoData}) connect(box, &QCheckBox::toggled, this, &ReconstructionPanel::changed);
  for (QComboBox* box : {m_mesher, m_splitTest, m_tets})
    connect(box, &QComboBox::currentIndexChanged, this, &ReconstructionPanel::changed);
  connect(m_epsilon, &QDoubleSpinBox::valueChanged, this, &ReconstructionPanel::changed);
  connect(m_progressive, &QCheckBox::toggled, this, &ReconstructionPanel::changed);
  connect(m_triangulation, &QComboBox::currentIndexChanged, this, &ReconstructionPanel::changed);
}

void ReconstructionPanel::doLoad(const Project& p) {
  m_epsilon->setValue(p.reconstruction.epsilon0);
  m_progressive->setChecked(p.reconstruction.progressive);
  selectData(m_triangulation, p.reconstruction.triangulation);
  m_maxTriangles->setValue(p.reconstruction.maxTriangles);
  m_epsilonAbs->setValue(p.reconstruction.epsilon);
  m_simplify->setChecked(p.reconstruction.simplify);
  selectData(m_mesher, p.reconstruction.mesher);
  selectData(m_splitTest, p.reconstruction.splitTest);
  selectData(m_tets, p.reconstruction.tets);
  m_keepNoData->setChecked(p.reconstruction.keepNoData);
}

void ReconstructionPanel::store(Project& p) const {
  p.reconstruction.epsilon0 = m_epsilon->value();
  p.reconstruction.progressive = m_progressive->isChecked();
  p.reconstruction.triangulation = m_triangulation->currentData().toString();
  p.reconstruction.maxTriangles = m_maxTriangles->value();
  p.reconstruction.epsilon = m_epsilonAbs->value();
  p.reconstruction.simplify = m_simplify->isChecked();
  p.reconstruction.mesher = m_mesher->currentData().toString();
  p.reconstruction.splitTest = m_splitTest->currentData().toString();
  p.reconstruction.tets = m_tets->currentData().toString();
  p.reconstruction.keepNoData = m_keepNoData->isChecked();
}

void ReconstructionPanel::setNote(const QString& note) { m_note->setText(note); }

// ---- Implicit ---------------------------------------------------------------------------

ImplicitPanel::ImplicitPanel(QWidget* parent) : SettingsPanel(parent) {
  auto* form = new QFormLayout(this);
  const auto I = app::kImplicit;
  m_isovalues = schemaWidget(new QLineEdit(this), I, "isovalues");
  m_isovalues->setPlaceholderText(tr("e.g. 300, 350, 400"));
  m_method = schemaWidget(combo(this, {{tr("auto"), "auto"},
                                       {tr("B-spline (binary search)"), "bspline"}, {tr("linear"), "linear"},
                                       {tr("marching cubes"), "mc"}, {tr("marching cubes, B-spline crossings"), "bspline-mc"}}),
                          I, "method");
  m_side = schemaWidget(combo(this, {{tr("interior f > τ"), "interior"}, {tr("exterior f ≤ τ"), "exterior"}}), I, "side");
  m_side->setToolTip(tr("Which side Export ▸ Region writes: interior (f > τ) or exterior (f ≤ τ)"));
  m_surfaceTolerance = schemaWidget(new QDoubleSpinBox(this), I, "surface_tolerance");
  m_surfaceTolerance->setDecimals(4);
  m_surfaceTolerance->setRange(0, 10);
  m_surfaceTolerance->setSingleStep(0.01);
  m_surfaceTolerance->setSuffix(tr(" samples"));
  m_interior = new QCheckBox(tr("f ≥ τ"), this);
  m_exterior = new QCheckBox(tr("f < τ"), this);
  m_volume = new QCheckBox(tr("shrunken tetrahedra f > τ (volumes)"), this);
  m_compare = new QCheckBox(tr("side by side (volumes)"), this);
  m_compare->setToolTip(tr("B-spline, linear and marching-cubes isosurfaces next to each other (Fig. 19)"));
  m_clipAxis = combo(this, {{tr("x"), "0"}, {tr("y"), "1"}, {tr("z"), "2"}});
  m_clip = new QSlider(Qt::Horizontal, this);
  m_clip->setRange(0, 100);
  m_clip->setObjectName("clipPlane");
  m_clipAxis->setObjectName("clipAxis");
  m_clip->setToolTip(tr("Clip plane position along the axis (100 %: no clipping)"));
  m_note = wrapLabel(this);
  form->addRow(tr("Isovalues"), m_isovalues);
  form->addRow(tr("Method"), m_method);
  form->addRow(tr("Region side"), m_side);
  form->addRow(tr("Surface tolerance"), m_surfaceTolerance);
  form->addRow(tr("Interior"), m_interior);
  form->addRow(tr("Exterior"), m_exterior);
  form->addRow(tr("Compare methods"), m_compare);
  form->addRow(tr("Interior volume"), m_volume);
  form->addRow(tr("Clip axis"), m_clipAxis);
  form->addRow(tr("Clip plane"), m_clip);
  form->addRow(m_note);
  connect(m_isovalues, &QLineEdit::editingFinished, this, &ImplicitPanel::changed);
  connect(m_method, &QComboBox::currentIndexChanged, this, &ImplicitPanel::changed);
  connect(m_side, &QComboBox::currentIndexChanged, this, &ImplicitPanel::changed);
  connect(m_surfaceTolerance, &QDoubleSpinBox::valueChanged, this, &ImplicitPanel::changed);
  connect(m_interior, &QCheckBox::toggled, this, &ImplicitPanel::changed);
  connect(m_exterior, &QCheckBox::toggled, this, &ImplicitPanel::changed);
  connect(m_volume, &QCheckBox::toggled, this, &ImplicitPanel::changed);
  connect(m_compare, &QCheckBox::toggled, this, &ImplicitPanel::changed);
  connect(m_clipAxis, &QComboBox::currentIndexChanged, this, &ImplicitPanel::changed);
  m_clip->setTracking(false); // one recomputation when the slider is released
  connect(m_clip, &QSlider::valueChanged, this, &ImplicitPanel::changed);
}

void ImplicitPanel::doLoad(const Project& p) {
  QStringList values;
  for (double v : p.implicit.isovalues) values << QString::number(v, 'g', 17);
  m_isovalues->setText(values.join(", "));
  selectData(m_method, p.implicit.method);
  selectData(m_side, p.implicit.side);
  m_surfaceTolerance->setValue(p.implicit.surfaceTolerance);
  m_interior->setChecked(p.implicit.showInterior);
  m_exterior->setChecked(p.implicit.showExterior);
  m_volume->setChecked(p.implicit.interiorVolume);
  m_compare->setChecked(p.implicit.compareMethods);
  selectData(m_clipAxis, QString::number(p.implicit.clipAxis));
  m_clip->setValue(int(std::lround(p.implicit.clipPosition * 100.0)));
}

void ImplicitPanel::store(Project& p) const {
  p.implicit.isovalues.clear();
  for (const QString& part : m_isovalues->text().split(QRegularExpression("[,;\\s]+"), Qt::SkipEmptyParts)) {
    bool ok = false;
    const double v = part.toDouble(&ok);
    if (ok && std::isfinite(v)) p.implicit.isovalues.push_back(v);
  }
  p.implicit.method = m_method->currentData().toString();
  p.implicit.side = m_side->currentData().toString();
  p.implicit.surfaceTolerance = m_surfaceTolerance->value();
  p.implicit.showInterior = m_interior->isChecked();
  p.implicit.showExterior = m_exterior->isChecked();
  p.implicit.interiorVolume = m_volume->isChecked();
  p.implicit.compareMethods = m_compare->isChecked();
  p.implicit.clipAxis = m_clipAxis->currentData().toInt();
  // Keep the stored position unless the slider moved (it has only 101 steps).
  if (int(std::lround(p.implicit.clipPosition * 100.0)) != m_clip->value())
    p.implicit.clipPosition = m_clip->value() / 100.0;
}

void ImplicitPanel::setNote(const QString& note) { m_note->setText(note); }

// ---- Slice ------------------------------------------------------------------------------

SlicePanel::SlicePanel(QWidget* parent) : SettingsPanel(parent) {
  auto* form = new QFormLayout(this);
  m_axis = combo(this, {{tr("x"), "0"}, {tr("y"), "1"}, {tr("z"), "2"}});
  m_axis->setObjectName("sliceAxis");
  m_index = new QSlider(Qt::Horizontal, this);
  m_index->setObjectName("sliceIndex");
  m_label = wrapLabel(this);
  m_withSurface = new QCheckBox(tr("with the isosurface in 3-D"), this);
  m_withSurface->setObjectName("sliceWithSurface");
  m_withSurface->setToolTip(tr("Draw the slice in the 3-D view together with the isosurface or interior volume"));
  form->addRow(tr("Axis"), m_axis);
  form->addRow(tr("Slice"), m_index);
  form->addRow(m_withSurface);
  form->addRow(m_label);
  connect(m_withSurface, &QCheckBox::toggled, this, &SlicePanel::changed);
  connect(m_axis, &QComboBox::currentIndexChanged, this, [this] {
    if (!signalsBlocked()) showIndex(-1); // a new axis starts at its middle slice
    changed();
  });
  connect(m_index, &QSlider::valueChanged, this, [this] {
    showIndex(m_index->value());
    changed();
  });
  showIndex(-1);
}

void SlicePanel::setDims(const std::vector<std::size_t>& dims) { m_dims = dims; }

void SlicePanel::showIndex(int index) {
  const int axis = m_axis->currentData().toString().toInt();
  const bool volume = m_dims.size() >= 3 && m_dims[2] > 1;
  const int n = volume ? int(m_dims[std::size_t(axis)]) : 1;
  const QSignalBlocker block(m_index);
  m_index->setRange(0, n - 1);
  m_index->setValue(index < 0 ? n / 2 : std::min(index, n - 1));
  m_index->setEnabled(volume);
  m_axis->setEnabled(volume);
  m_withSurface->setEnabled(volume);
  m_label->setText(volume ? tr("%1 = %2 of 0 … %3").arg(m_axis->currentText()).arg(m_index->value()).arg(n - 1)
                          : tr("Slices are for volumes."));
}

void SlicePanel::doLoad(const Project& p) {
  {
    const QSignalBlocker block(m_axis);
    selectData(m_axis, QString::number(p.view.sliceAxis));
  }
  {
    const QSignalBlocker block(m_withSurface);
    m_withSurface->setChecked(p.view.sliceWithSurface);
  }
  showIndex(p.view.sliceIndex);
}

void SlicePanel::store(Project& p) const {
  p.view.sliceWithSurface = m_withSurface->isChecked();
  const int axis = m_axis->currentData().toString().toInt();
  if (axis != p.view.sliceAxis) {
    p.view.sliceAxis = axis;
    p.view.sliceIndex = -1;
  }
  const bool volume = m_dims.size() >= 3 && m_dims[2] > 1;
  if (!volume) return;
  const int n = int(m_dims[std::size_t(axis)]);
  const int shown = p.view.sliceIndex < 0 ? n / 2 : std::min(p.view.sliceIndex, n - 1);
  if (m_index->value() != shown) p.view.sliceIndex = m_index->value(); // moved by the user
}

// ---- Stream -----------------------------------------------------------------------------

StreamPanel::StreamPanel(QWidget* parent) : SettingsPanel(parent) {
  auto* form = new QFormLayout(this);
  auto* buttons = new QGridLayout; // two rows: a narrow dock leaves the viewport its width
  m_play = new QPushButton(tr("Play"), this);
  m_pause = new QPushButton(tr("Pause"), this);
  m_step = new QPushButton(tr("Step channel"), this);
  m_reset = new QPushButton(tr("Reset"), this);
  buttons->addWidget(m_play, 0, 0);
  buttons->addWidget(m_pause, 0, 1);
  buttons->addWidget(m_step, 1, 0);
  buttons->addWidget(m_reset, 1, 1);
  form->addRow(buttons);
  m_bandwidth = new QDoubleSpinBox(this);
  m_bandwidth->setRange(0.01, 1e6);
  m_bandwidth->setDecimals(2);
  m_bandwidth->setSuffix(tr(" kB/s"));
  form->addRow(tr("Bandwidth"), m_bandwidth);
  m_received = wrapLabel(this);
  form->addRow(m_received);
  connect(m_play, &QPushButton::clicked, this, &StreamPanel::playRequested);
  connect(m_pause, &QPushButton::clicked, this, &StreamPanel::pauseRequested);
  connect(m_step, &QPushButton::clicked, this, &StreamPanel::stepRequested);
  connect(m_reset, &QPushButton::clicked, this, &StreamPanel::resetRequested);
  connect(m_bandwidth, &QDoubleSpinBox::valueChanged, this, &StreamPanel::changed);
  setProgress(0, 0, 0, 0, false);
}

void StreamPanel::doLoad(const Project& p) { m_bandwidth->setValue(p.stream.bandwidthKBps); }

void StreamPanel::store(Project& p) const { p.stream.bandwidthKBps = m_bandwidth->value(); }

void StreamPanel::setProgress(quint64 bytes, quint64 total, int channels, int channelCount, bool playing) {
  m_received->setText(tr("received %1 of %2 bytes<br>channels decoded: %3 of %4")
                          .arg(bytes)
                          .arg(total)
                          .arg(channels)
                          .arg(channelCount));
  m_play->setEnabled(!playing && total > 0 && bytes < total);
  m_pause->setEnabled(playing);
  m_step->setEnabled(total > 0 && bytes < total);
  m_reset->setEnabled(total > 0);
}

void StreamPanel::setNetworkProgress(quint64 bytes, quint64 total, int channels, int channelCount, double bytesPerSecond,
                                     const QString& source, bool receiving) {
  m_received->setText(tr("%1 (%7)<br>received %2 of %3 bytes, %4 kB/s<br>channels decoded: %5 of %6")
                          .arg(source.toHtmlEscaped())
                          .arg(bytes)
                          .arg(total)
                          .arg(bytesPerSecond / 1000.0, 0, 'f', 1)
                          .arg(channels)
                          .arg(channelCount)
                          .arg(receiving ? tr("receiving") : tr("done")));
  for (QPushButton* b : {m_play, m_pause, m_step, m_reset}) b->setEnabled(false); // nothing to simulate
}

// ---- Statistics -------------------------------------------------------------------------

StatisticsPanel::StatisticsPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  m_report = wrapLabel(this);
  m_current = wrapLabel(this);
  m_methods = wrapLabel(this);
  m_methods->hide();
  layout->addWidget(m_report);
  layout->addWidget(m_current);
  layout->addWidget(m_methods);
  auto* chart = new QChart;
  chart->setTitle(tr("Progressive reconstruction"));
  chart->legend()->setAlignment(Qt::AlignBottom);
  m_psnr = new QLineSeries(chart);
  m_psnr->setName(tr("PSNR (dB)"));
  m_psnr->setPointsVisible(true);
  m_triangles = new QLineSeries(chart);
  m_triangles->setName(tr("triangles"));
  m_triangles->setPointsVisible(true);
  chart->addSeries(m_psnr);
  chart->addSeries(m_triangles);
  m_x = new QValueAxis(chart);
  m_x->setTitleText(tr("bytes received"));
  m_x->setLabelFormat("%d");
  m_yPsnr = new QValueAxis(chart);
  m_yPsnr->setTitleText(tr("PSNR (dB)"));
  m_yPsnr->setLabelFormat("%d");
  m_yTriangles = new QValueAxis(chart);
  m_yTriangles->setTitleText(tr("triangles"));
  m_yTriangles->setLabelFormat("%d");
  for (QValueAxis* axis : {m_x, m_yPsnr, m_yTriangles}) {
    axis->setTickCount(5);
    QFont font = axis->labelsFont();
    font.setPointSizeF(font.pointSizeF() * 0.85); // a dock is narrow: labels must not be elided
    axis->setLabelsFont(font);
  }
  m_x->setTickCount(3); // 0, half, all: five byte counts do not fit a dock's width
  chart->setMargins(QMargins(2, 2, 2, 2));
  chart->setBackgroundRoundness(0);
  chart->addAxis(m_x, Qt::AlignBottom);
  chart->addAxis(m_yPsnr, Qt::AlignLeft);
  chart->addAxis(m_yTriangles, Qt::AlignRight);
  m_psnr->attachAxis(m_x);
  m_psnr->attachAxis(m_yPsnr);
  m_triangles->attachAxis(m_x);
  m_triangles->attachAxis(m_yTriangles);
  m_chart = new QChartView(chart, this);
  m_chart->setRenderHint(QPainter::Antialiasing);
  m_chart->setMinimumHeight(280); // room for the vertical axis titles, which Qt Charts elides
  layout->addWidget(m_chart, 1);
  m_report->setText(tr("Not compressed yet."));
  clearPlot();
}

void StatisticsPanel::setReport(const compress::CompressReport& r, double elapsedMs) {
  QStringList timings;
  for (const auto& [stage, ms] : r.timingsMs) timings << QString("%1 %2 ms").arg(QString::fromStdString(stage)).arg(ms, 0, 'f', 1);
  m_report->setText(tr("<b>Compression</b><br>%1 → %2 bytes, ratio %3, %4 bits/value<br>"
                       "PSNR %5 dB, RMSE %6, max error %7<br>kept %8 of %9 coefficients, "
                       "%10 levels, %11 bits, %12 channels<br>%13 ms total (%14)")
                       .arg(r.originalBytes)
                       .arg(r.compressedBytes)
                       .arg(number(r.ratio), number(r.bitsPerValue), number(r.psnrDb),
                            number(r.rmse), number(r.maxAbsError))
                       .arg(r.keptCoefficients)
                       .arg(r.totalCoefficients)
                       .arg(r.levels)
                       .arg(r.quantBits)
                       .arg(r.channels.size())
                       .arg(elapsedMs, 0, 'f', 0)
                       .arg(timings.join(", ")));
}

void StatisticsPanel::setReconstruction(int channels, double psnr, std::size_t triangles) {
  m_current->setText(tr("<b>Shown</b>: %1 channels, PSNR %2, %3 triangles")
                         .arg(channels)
                         .arg(std::isnan(psnr) ? tr("— (no original samples)") : number(psnr) + tr(" dB"))
                         .arg(triangles));
}

namespace {

/// The axis end 4 · step for values up to \p max with a 1-2-5 step (at least \p minStep): five
/// ticks at round numbers, distinct even with an integer label format.
double niceAxisEnd(double max, double minStep) {
  const double raw = std::max(minStep, max / 4.0);
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * decade >= raw) return 4.0 * m * decade;
  return 40.0 * decade;
}

} // namespace

void StatisticsPanel::clearPlot() {
  m_psnr->clear();
  m_triangles->clear();
  // Before data: round ranges whose five tick labels differ (an integer axis over 0 … 1 read
  // "0 0 0 0 0").
  m_x->setRange(0, niceAxisEnd(10'000, 1));
  m_yPsnr->setRange(0, 60);
  m_yPsnr->setTickCount(7);
  m_yTriangles->setRange(0, niceAxisEnd(1'000, 1));
}

void StatisticsPanel::addPoint(quint64 bytes, double psnr, std::size_t triangles) {
  const double y = std::isfinite(psnr) ? psnr : 100.0; // lossless: off the usual scale
  // One point per channel: a channel reported again (same byte count) replaces its point.
  if (m_psnr->count() > 0 && m_psnr->at(m_psnr->count() - 1).x() == double(bytes)) {
    m_psnr->remove(m_psnr->count() - 1);
    m_triangles->remove(m_triangles->count() - 1);
  }
  m_psnr->append(double(bytes), y);
  m_triangles->append(double(bytes), double(triangles));
  double maxX = 1, maxP = 1, maxT = 1, minP = 1e300;
  for (const QPointF& p : m_psnr->points()) {
    maxX = std::max(maxX, p.x());
    maxP = std::max(maxP, p.y());
    minP = std::min(minP, p.y());
  }
  for (const QPointF& p : m_triangles->points()) maxT = std::max(maxT, p.y());
  m_x->setRange(0, niceAxisEnd(maxX * 1.05, 1));
  // PSNR in 10 dB steps (a label every step).
  const double low = std::max(0.0, std::floor(minP / 10) * 10);
  const double high = std::max(low + 10, std::ceil(maxP / 10) * 10);
  m_yPsnr->setRange(low, high);
  m_yPsnr->setTickCount(std::clamp(int(std::lround((high - low) / 10)) + 1, 2, 11));
  m_yTriangles->setRange(0, niceAxisEnd(maxT * 1.1, 1));
}

int StatisticsPanel::pointCount() const { return int(m_psnr->count()); }
QList<QPointF> StatisticsPanel::psnrPoints() const { return m_psnr->points(); }
QList<QPointF> StatisticsPanel::trianglePoints() const { return m_triangles->points(); }
QString StatisticsPanel::text() const {
  return m_report->text() + "\n" + m_current->text() + (m_methods->isHidden() ? QString() : "\n" + m_methods->text());
}

void StatisticsPanel::setMethodTriangles(const std::optional<std::array<std::size_t, 3>>& t) {
  m_methods->setVisible(t.has_value());
  m_methods->setText(t ? tr("<b>Methods</b> (left to right): B-spline %1, linear %2, marching cubes %3 triangles")
                             .arg((*t)[0])
                             .arg((*t)[1])
                             .arg((*t)[2])
                       : QString());
}

} // namespace splinewave::ui
