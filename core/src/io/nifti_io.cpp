// SPDX-License-Identifier: AGPL-3.0-or-later
// NIfTI-1/2 reader and writer (see nifti_io.hpp). NIfTI-1 headers through niftiio; NIfTI-2
// headers parsed from nifti2.h's packed struct; data written with znzlib (gzip for .gz).
#include "splinewave/io/nifti_io.hpp"

#include "path_util.hpp"

#include "splinewave/error.hpp"
#include "splinewave/util/atomic_file.hpp"
#include "splinewave/io/output_values.hpp"
#include "splinewave/io/sample_codec.hpp"

#include <nifti1_io.h>
#include <nifti2.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>

namespace splinewave::io {

namespace fs = std::filesystem;
using grid::ValueType;

namespace {

using detail::endsWith;

std::optional<ValueType> fromNiftiType(int datatype) {
  switch (datatype) {
  case DT_UINT8: return ValueType::UInt8;
  case DT_INT8: return ValueType::Int8;
  case DT_UINT16: return ValueType::UInt16;
  case DT_INT16: return ValueType::Int16;
  case DT_UINT32: return ValueType::UInt32;
  case DT_INT32: return ValueType::Int32;
  case DT_FLOAT32: return ValueType::Float32;
  case DT_FLOAT64: return ValueType::Float64;
  default: return std::nullopt;
  }
}

int toNiftiType(ValueType t) {
  switch (t) {
  case ValueType::UInt8: return DT_UINT8;
  case ValueType::Int8: return DT_INT8;
  case ValueType::UInt16: return DT_UINT16;
  case ValueType::Int16: return DT_INT16;
  case ValueType::UInt32: return DT_UINT32;
  case ValueType::Int32: return DT_INT32;
  case ValueType::Float32: return DT_FLOAT32;
  case ValueType::Float64: return DT_FLOAT64;
  }
  return DT_FLOAT64;
}

struct ZnzCloser {
  void operator()(znzFile f) const {
    znzFile file = f;
    znzclose(file);
  }
};
using ZnzPtr = std::unique_ptr<std::remove_pointer_t<znzFile>, ZnzCloser>;

struct NiftiImageFree {
  void operator()(nifti_image* nim) const { nifti_image_free(nim); }
};

/// Bytes available in \p file (decompressed for .gz), counted at most up to \p needed: for gzip,
/// the ISIZE trailer answers quickly when it covers the need, else the stream is decompressed
/// in small chunks and counted (no large allocation).
std::uint64_t availableBytes(const std::string& file, std::uint64_t needed) {
  std::error_code ec;
  const std::uint64_t onDisk = fs::file_size(file, ec);
  if (ec) throw FileError(file, "cannot determine the file size: " + ec.message());
  if (!endsWith(file, ".gz")) return onDisk;
  if (needed < (std::uint64_t(1) << 32) && onDisk >= 18) {
    std::ifstream in(file, std::ios::binary);
    in.seekg(std::streamoff(onDisk - 4));
    unsigned char b[4] = {0, 0, 0, 0};
    in.read(reinterpret_cast<char*>(b), 4);
    const std::uint64_t isize = b[0] | (b[1] << 8) | (b[2] << 16) | (std::uint64_t(b[3]) << 24);
    if (in && isize >= needed) return isize;
  }
  ZnzPtr f(znzopen(file.c_str(), "rb", 1));
  if (!f) throw FileError(file, "cannot open for reading");
  std::vector<char> buf(1 << 16);
  std::uint64_t total = 0;
  while (total < needed) {
    const std::size_t n = znzread(buf.data(), 1, buf.size(), f.get());
    if (n == 0) break;
    total += n;
  }
  return total;
}

void checkDataFits(const std::string& path, const std::string& imageFile, std::uint64_t voxOffset,
                   std::uint64_t dataBytes) {
  const std::uint64_t needed = voxOffset + dataBytes;
  const std::uint64_t have = availableBytes(imageFile, needed);
  if (have < needed)
    throw FileError(path, "image data past the end of the file: header says vox_offset " +
                              std::to_string(voxOffset) + " + " + std::to_string(dataBytes) +
                              " data bytes = " + std::to_string(needed) + " bytes, but " +
                              (imageFile != path ? imageFile + " has " : "the file has ") +
                              std::to_string(have) + (endsWith(imageFile, ".gz") ? " decompressed" : "") +
                              " bytes");
}

std::uint64_t checkedDims(const std::string& path, std::int64_t ndim, const std::int64_t* dim,
                          std::vector<std::size_t>& dims) {
  if (ndim < 1 || ndim > 7) throw FileError(path, "invalid NIfTI header: dim[0] = " + std::to_string(ndim) + " (must be 1..7)");
  std::vector<std::uint64_t> d;
  std::string text;
  for (int i = 1; i <= ndim; ++i) {
    if (i > 1) text += 'x';
    text += std::to_string(dim[i]);
    if (dim[i] < 1) throw FileError(path, "invalid NIfTI dims " + text + "...: every dim must be at least 1");
    d.push_back(std::uint64_t(dim[i]));
  }
  const auto count = grid::checkedSampleCount(d);
  if (!count) throw FileError(path, "invalid NIfTI dims " + text + ": more than 2^34 samples");
  dims.assign(d.begin(), d.end());
  return *count;
}

/// Scaling, NaN mask, origin: shared by both header versions.
void finishGrid(grid::Grid& g) {
  grid::MedicalGeometry& m = *g.medical;
  if (m.sclSlope != 0 && std::isfinite(m.sclSlope) && std::isfinite(m.sclInter) &&
      !(m.sclSlope == 1 && m.sclInter == 0))
    for (double& v : g.values) v = v * m.sclSlope + m.sclInter;
  std::vector<std::uint8_t> mask(g.values.size(), 0);
  bool any = false;
  for (std::size_t i = 0; i < g.values.size(); ++i)
    if (std::isnan(g.values[i])) mask[i] = 1, any = true;
  if (any) g.noData = std::move(mask);
  g.origin.assign(g.rank(), 0.0);
  const bool useSform = m.qformCode <= 0 && m.sformCode > 0;
  const double off[3] = {useSform ? m.srow[0][3] : m.qoffsetX, useSform ? m.srow[1][3] : m.qoffsetY,
                         useSform ? m.srow[2][3] : m.qoffsetZ};
  for (std::size_t a = 0; a < std::min<std::size_t>(3, g.rank()); ++a) g.origin[a] = off[a];
}

double spacingFromPixdim(double p) {
  p = std::fabs(p);
  return (std::isfinite(p) && p > 0) ? p : 1.0;
}

/// Reads g.values.size() samples of \p type at byte \p offset of the open file \p f in
/// chunks (no NaN "fixing", unlike niftiio's loader), byte-swapping if \p swap.
void readSamples(const std::string& path, znzFile f, std::uint64_t offset, ValueType type, bool swap,
                 std::vector<double>& values) {
  if (znzseek(f, znz_off_t(offset), SEEK_SET) < 0) throw FileError(path, "cannot seek to the image data");
  const std::size_t sampleSize = grid::valueTypeSize(type);
  constexpr std::size_t kChunk = std::size_t(1) << 20;
  std::vector<unsigned char> buf;
  for (std::size_t done = 0; done < values.size();) {
    const std::size_t n = std::min(kChunk, values.size() - done);
    buf.resize(n * sampleSize);
    if (znzread(buf.data(), 1, buf.size(), f) != buf.size())
      throw FileError(path, "reading the image data failed after " + std::to_string(done * sampleSize) +
                                " bytes (truncated or corrupt file)");
    decodeSamples(buf.data(), n, type, swap, values.data() + done);
    done += n;
  }
}

/// What a lattice read needs: the caller's choice, and where the full dims go.
struct LatticeRead {
  const grid::LatticeChoice* choose = nullptr;
  std::vector<std::size_t>* fullDims = nullptr;
};

/// Reads the samples of \p g (whose dims are the file's) at byte \p offset of \p f: all of them,
/// or with \p read.choose only those nearest its lattice's points — the x rows it needs, skipping
/// the others, read one by one. Leaves \p g's dims and geometry on what was read.
void readImage(const std::string& path, znzFile f, std::uint64_t offset, bool swap, const LatticeRead& read,
               grid::Grid& g) {
  if (!read.choose) {
    g.values.resize(g.size());
    readSamples(path, f, offset, g.sourceType, swap, g.values);
    return;
  }
  *read.fullDims = g.dims;
  const grid::SubLattice lattice = (*read.choose)(g.dims);
  if (lattice.dims.size() != g.dims.size()) throw InvalidArgument("lattice: rank differs from the file's");
  const std::size_t nx = g.dims[0], sampleSize = grid::valueTypeSize(g.sourceType);
  std::vector<unsigned char> bytes(nx * sampleSize);
  std::vector<double> row(nx);
  g.values.assign(lattice.size(), 0.0);
  std::vector<std::size_t> index(g.rank(), 0); // lattice index of the row, axes 1.. (index[0] unused)
  for (std::size_t out = 0; out < g.values.size(); out += lattice.dims[0]) {
    std::size_t source = 0, stride = 1; // row number in the file (rows only ever move forward)
    for (std::size_t a = 1; a < g.rank(); ++a) {
      source += lattice.nearestSample(a, index[a], g.dims[a]) * stride;
      stride *= g.dims[a];
    }
    const std::uint64_t at = offset + std::uint64_t(source) * bytes.size();
    if (znzseek(f, znz_off_t(at), SEEK_SET) < 0 || znzread(bytes.data(), 1, bytes.size(), f) != bytes.size())
      throw FileError(path, "reading the image data failed at byte " + std::to_string(at) +
                                " (truncated or corrupt file)");
    decodeSamples(bytes.data(), nx, g.sourceType, swap, row.data());
    for (std::size_t i = 0; i < lattice.dims[0]; ++i) g.values[out + i] = row[lattice.nearestSample(0, i, nx)];
    for (std::size_t a = 1; a < g.rank() && ++index[a] == lattice.dims[a]; ++a) index[a] = 0;
  }
  g.dims = lattice.dims;
}

/// The spacing and sform axes of a lattice read (\p fullDims set by readImage), after finishGrid.
void finishLattice(grid::Grid& g, const LatticeRead& read) {
  if (!read.choose) return;
  std::vector<double> step(g.rank(), 1.0);
  for (std::size_t a = 0; a < g.rank(); ++a)
    if (g.dims[a] > 1) step[a] = double((*read.fullDims)[a] - 1) / double(g.dims[a] - 1);
  grid::scaleSampleGeometry(g, step);
}

grid::Grid readNifti1(const std::string& path, const LatticeRead& read) {
  nifti_set_debug_level(0);
  std::unique_ptr<nifti_image, NiftiImageFree> nim(nifti_image_read(path.c_str(), 0));
  if (!nim) throw FileError(path, "not a readable NIfTI-1 file (nifti_image_read rejected the header)");
  grid::Grid g;
  std::int64_t dim[8];
  for (int i = 0; i < 8; ++i) dim[i] = nim->dim[i];
  const std::uint64_t count = checkedDims(path, nim->ndim, dim, g.dims);
  const auto type = fromNiftiType(nim->datatype);
  if (!type)
    throw FileError(path, std::string("unsupported NIfTI datatype ") + std::to_string(nim->datatype) + " (" +
                              nifti_datatype_string(nim->datatype) + ")");
  g.sourceType = *type;
  const std::string imageFile = nim->iname ? nim->iname : path;
  if (nim->iname_offset < 0) throw FileError(path, "invalid NIfTI header: negative vox_offset");
  checkDataFits(path, imageFile, std::uint64_t(nim->iname_offset), count * grid::valueTypeSize(*type));
  {
    ZnzPtr f(znzopen(imageFile.c_str(), "rb", nifti_is_gzfile(imageFile.c_str())));
    if (!f) throw FileError(imageFile, "cannot open for reading");
    readImage(path, f.get(), std::uint64_t(nim->iname_offset), nim->byteorder != nifti_short_order(), read, g);
  }
  g.spacing.resize(g.rank());
  for (std::size_t a = 0; a < g.rank(); ++a) g.spacing[a] = spacingFromPixdim(nim->pixdim[a + 1]);

  grid::MedicalGeometry m;
  m.niftiVersion = 1;
  m.qformCode = nim->qform_code;
  m.sformCode = nim->sform_code;
  m.quaternB = nim->quatern_b, m.quaternC = nim->quatern_c, m.quaternD = nim->quatern_d;
  m.qoffsetX = nim->qoffset_x, m.qoffsetY = nim->qoffset_y, m.qoffsetZ = nim->qoffset_z;
  m.qfac = nim->qfac < 0 ? -1 : 1;
  if (m.sformCode > 0)
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) m.srow[r][c] = nim->sto_xyz.m[r][c];
  m.xyztUnits = nim->xyz_units | nim->time_units;
  m.sclSlope = nim->scl_slope, m.sclInter = nim->scl_inter;
  m.description.assign(nim->descrip, strnlen(nim->descrip, sizeof(nim->descrip)));
  g.medical = m;
  finishGrid(g);
  finishLattice(g, read);
  return g;
}

template <typename T> void swapField(T& v) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  std::reverse(b, b + sizeof(T));
  std::memcpy(&v, b, sizeof(T));
}

grid::Grid readNifti2(const std::string& path, znzFile f, bool swap, const LatticeRead& read) {
  nifti_2_header h;
  if (znzread(&h, 1, sizeof h, f) != sizeof h) throw FileError(path, "truncated NIfTI-2 header");
  if (swap) {
    swapField(h.sizeof_hdr), swapField(h.datatype), swapField(h.bitpix);
    for (auto& d : h.dim) swapField(d);
    for (auto& p : h.pixdim) swapField(p);
    swapField(h.vox_offset), swapField(h.scl_slope), swapField(h.scl_inter);
    swapField(h.qform_code), swapField(h.sform_code), swapField(h.xyzt_units);
    swapField(h.quatern_b), swapField(h.quatern_c), swapField(h.quatern_d);
    swapField(h.qoffset_x), swapField(h.qoffset_y), swapField(h.qoffset_z);
    for (int c = 0; c < 4; ++c) swapField(h.srow_x[c]), swapField(h.srow_y[c]), swapField(h.srow_z[c]);
  }
  if (std::memcmp(h.magic, "n+2", 4) != 0)
    throw FileError(path, std::memcmp(h.magic, "ni2", 4) == 0
                              ? "NIfTI-2 header/image pairs (.hdr/.img) are not supported; use a single .nii"
                              : "invalid NIfTI-2 header: bad magic");
  grid::Grid g;
  std::int64_t dim[8];
  for (int i = 0; i < 8; ++i) dim[i] = h.dim[i];
  const std::uint64_t count = checkedDims(path, h.dim[0], dim, g.dims);
  const auto type = fromNiftiType(h.datatype);
  if (!type) throw FileError(path, "unsupported NIfTI datatype " + std::to_string(h.datatype));
  g.sourceType = *type;
  if (h.vox_offset < std::int64_t(sizeof h))
    throw FileError(path, "invalid NIfTI-2 header: vox_offset " + std::to_string(h.vox_offset) + " inside the header");
  checkDataFits(path, path, std::uint64_t(h.vox_offset), count * grid::valueTypeSize(*type));

  readImage(path, f, std::uint64_t(h.vox_offset), swap, read, g);
  g.spacing.resize(g.rank());
  for (std::size_t a = 0; a < g.rank(); ++a) g.spacing[a] = spacingFromPixdim(h.pixdim[a + 1]);
  grid::MedicalGeometry m;
  m.niftiVersion = 2;
  m.qformCode = h.qform_code, m.sformCode = h.sform_code;
  m.quaternB = h.quatern_b, m.quaternC = h.quatern_c, m.quaternD = h.quatern_d;
  m.qoffsetX = h.qoffset_x, m.qoffsetY = h.qoffset_y, m.qoffsetZ = h.qoffset_z;
  m.qfac = h.pixdim[0] < 0 ? -1 : 1;
  for (int c = 0; c < 4; ++c) m.srow[0][c] = h.srow_x[c], m.srow[1][c] = h.srow_y[c], m.srow[2][c] = h.srow_z[c];
  m.xyztUnits = h.xyzt_units;
  m.sclSlope = h.scl_slope, m.sclInter = h.scl_inter;
  m.description.assign(h.descrip, strnlen(h.descrip, sizeof(h.descrip)));
  g.medical = m;
  finishGrid(g);
  finishLattice(g, read);
  return g;
}

template <typename H> void fillHeader(H& h, const grid::Grid& g, const grid::MedicalGeometry& m,
                                      int datatype, int voxOffset) {
  h.sizeof_hdr = sizeof(H);
  h.dim[0] = decltype(+h.dim[0])(g.rank());
  for (int i = 1; i < 8; ++i) h.dim[i] = 1;
  for (std::size_t a = 0; a < g.rank(); ++a) h.dim[a + 1] = decltype(+h.dim[0])(g.dims[a]);
  h.datatype = decltype(h.datatype)(datatype);
  h.bitpix = decltype(h.bitpix)(8 * grid::valueTypeSize(g.sourceType));
  h.pixdim[0] = m.qfac < 0 ? -1 : 1;
  for (int i = 1; i < 8; ++i) h.pixdim[i] = 1;
  for (std::size_t a = 0; a < g.rank(); ++a) h.pixdim[a + 1] = g.spacing.empty() ? 1.0 : g.spacing[a];
  h.vox_offset = voxOffset;
  h.scl_slope = decltype(+h.scl_slope)(m.sclSlope);
  h.scl_inter = decltype(+h.scl_inter)(m.sclInter);
  h.xyzt_units = decltype(h.xyzt_units)(m.xyztUnits);
  std::strncpy(h.descrip, m.description.c_str(), sizeof(h.descrip) - 1);
  h.qform_code = decltype(h.qform_code)(m.qformCode);
  h.sform_code = decltype(h.sform_code)(m.sformCode);
  h.quatern_b = decltype(+h.quatern_b)(m.quaternB);
  h.quatern_c = decltype(+h.quatern_b)(m.quaternC);
  h.quatern_d = decltype(+h.quatern_b)(m.quaternD);
  h.qoffset_x = decltype(+h.quatern_b)(m.qoffsetX);
  h.qoffset_y = decltype(+h.quatern_b)(m.qoffsetY);
  h.qoffset_z = decltype(+h.quatern_b)(m.qoffsetZ);
  for (int c = 0; c < 4; ++c) {
    h.srow_x[c] = decltype(+h.quatern_b)(m.srow[0][c]);
    h.srow_y[c] = decltype(+h.quatern_b)(m.srow[1][c]);
    h.srow_z[c] = decltype(+h.quatern_b)(m.srow[2][c]);
  }
}

} // namespace

namespace {

grid::Grid readNiftiFile(const std::string& path, const LatticeRead& read) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw FileError(path, "file not found");
  const bool gz = endsWith(path, ".gz");
  ZnzPtr f(znzopen(path.c_str(), "rb", gz ? 1 : 0));
  if (!f) throw FileError(path, "cannot open for reading");
  std::int32_t sizeofHdr = 0;
  if (znzread(&sizeofHdr, 1, 4, f.get()) != 4) throw FileError(path, "not a NIfTI file: shorter than 4 bytes");
  std::int32_t swapped = sizeofHdr;
  swapField(swapped);
  if (sizeofHdr == 540 || swapped == 540) {
    znzseek(f.get(), 0, SEEK_SET);
    return readNifti2(path, f.get(), sizeofHdr != 540, read);
  }
  if (sizeofHdr != 348 && swapped != 348)
    throw FileError(path, "not a NIfTI file: sizeof_hdr is " + std::to_string(sizeofHdr) + " (expected 348 or 540)");
  f.reset();
  return readNifti1(path, read);
}

} // namespace

grid::Grid readNifti(const std::string& path) { return readNiftiFile(path, {}); }

grid::Grid readNiftiLattice(const std::string& path, const grid::LatticeChoice& choose, std::vector<std::size_t>& fullDims) {
  return readNiftiFile(path, {&choose, &fullDims});
}

namespace {

/// Header first, then the samples chunk by chunk through znzlib (gzip for .gz).
class NiftiWriter final : public GridWriter {
public:
  /// \p noData: g's mask (moved in by openNiftiWriter, copied by writeNifti).
  NiftiWriter(const grid::Grid& g, std::vector<std::uint8_t> noData, const std::string& path)
      : m_path(path), m_noData(std::move(noData)), m_type(g.sourceType), m_tmp(path), m_count{path, g.size()} {
    checkShapeForWriting(g, path);
    if (g.rank() > 7) throw FileError(path, "NIfTI holds at most 7 axes; this grid has " + std::to_string(g.rank()));
    grid::MedicalGeometry m;
    if (g.medical) {
      m = *g.medical;
    } else {
      m.qformCode = NIFTI_XFORM_SCANNER_ANAT;
      if (g.origin.size() > 0) m.qoffsetX = g.origin[0];
      if (g.origin.size() > 1) m.qoffsetY = g.origin[1];
      if (g.origin.size() > 2) m.qoffsetZ = g.origin[2];
    }
    const bool big = std::any_of(g.dims.begin(), g.dims.end(), [](std::size_t d) { return d > 32767; });
    const int version = (m.niftiVersion == 2 || big) ? 2 : 1;
    m.niftiVersion = version;
    m_scaled = m.sclSlope != 0 && std::isfinite(m.sclSlope) && std::isfinite(m.sclInter) &&
               !(m.sclSlope == 1 && m.sclInter == 0);
    if (!m_scaled) m.sclSlope = 0, m.sclInter = 0;
    m_slope = m.sclSlope, m_inter = m.sclInter;

    std::vector<unsigned char> header;
    if (version == 1) {
      nifti_1_header h;
      std::memset(&h, 0, sizeof h);
      fillHeader(h, g, m, toNiftiType(m_type), 352);
      h.regular = 'r';
      std::memcpy(h.magic, "n+1", 4);
      header.assign(reinterpret_cast<unsigned char*>(&h), reinterpret_cast<unsigned char*>(&h) + sizeof h);
    } else {
      nifti_2_header h;
      std::memset(&h, 0, sizeof h);
      fillHeader(h, g, m, toNiftiType(m_type), 544);
      std::memcpy(h.magic, "n+2\0\r\n\032\n", 8);
      header.assign(reinterpret_cast<unsigned char*>(&h), reinterpret_cast<unsigned char*>(&h) + sizeof h);
    }
    header.resize(header.size() + 4, 0); // no extensions

    m_sentinel = isFloatType(m_type) ? std::numeric_limits<double>::quiet_NaN() : lowestValue(m_type);
    m_file.reset(znzopen(m_tmp.tempPath().c_str(), "wb", endsWith(path, ".gz") ? 1 : 0));
    if (!m_file) throw FileError(path, "cannot open the temporary file " + m_tmp.tempPath() + " for writing");
    m_ok = znzwrite(header.data(), 1, header.size(), m_file.get()) == header.size();
  }

  void append(std::span<const double> values) override {
    const std::size_t first = m_count.done;
    m_count.add(values.size());
    const std::size_t sampleSize = grid::valueTypeSize(m_type);
    constexpr std::size_t kChunk = std::size_t(1) << 18;
    for (std::size_t done = 0; m_ok && done < values.size();) {
      const std::size_t n = std::min(kChunk, values.size() - done);
      m_chunk.resize(n);
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t k = first + done + i;
        if (!m_noData.empty() && m_noData[k]) m_chunk[i] = m_sentinel;
        else m_chunk[i] = m_scaled ? (values[done + i] - m_inter) / m_slope : values[done + i];
      }
      m_buf.resize(n * sampleSize);
      encodeSamples(m_chunk.data(), n, m_type, false, m_buf.data());
      m_ok = znzwrite(m_buf.data(), 1, m_buf.size(), m_file.get()) == m_buf.size();
      done += n;
    }
  }

  void finish() override {
    m_count.checkComplete();
    znzFile raw = m_file.release();
    const int closed = znzclose(raw);
    if (!m_ok || closed != 0) throw FileError(m_path, "write failed (disk full?)");
    m_tmp.commit();
  }

private:
  std::string m_path;
  std::vector<std::uint8_t> m_noData;
  ValueType m_type;
  util::AtomicFile m_tmp;
  SampleCounter m_count;
  ZnzPtr m_file;
  bool m_ok = false, m_scaled = false;
  double m_slope = 0, m_inter = 0, m_sentinel = 0;
  std::vector<double> m_chunk;
  std::vector<unsigned char> m_buf;
};

} // namespace

std::unique_ptr<GridWriter> openNiftiWriter(grid::Grid shape, const std::string& path) {
  return makeStreamingWriter<NiftiWriter>(std::move(shape), path, path);
}

void writeNifti(const grid::Grid& g, const std::string& path) {
  checkGridForWriting(g, path);
  NiftiWriter w(g, g.noData, path);
  w.append(g.values);
  w.finish();
}

} // namespace splinewave::io
