#!/usr/bin/env python3
# SPDX-License-Identifier: AGPL-3.0-or-later
"""Writes DICOM test series (python3-pydicom) from the sample MRI (a NIfTI-1 .nii.gz of uint8
voxels, read here with gzip + struct) into OUTDIR, one folder per case, and prints a JSON object
describing them (UIDs, spacing, orientation, slope/intercept, what was removed):

  series/      every z slice of the MRI as one MR file, file names shuffled (IM_<random>), stored
               uint16 = voxel, RescaleSlope 2, RescaleIntercept -10, PixelSpacing 1.2 (rows) \\
               0.8 (columns), slices 1.5 mm apart along the normal of an oblique orientation
  two/         the first NSMALL slices as two series (different SeriesInstanceUID) in one folder
  gap/         the first NSMALL slices with slice GAP_AT removed
  unequal/     the first NSMALL slices with slice UNEQUAL_AT moved by 0.6 mm along the normal
  syntax/      the first NSMALL slices, one of them declared MPEG-2 (a transfer syntax without a
               decoder) with encapsulated pixel data
  multiframe/  the first NSMALL slices as one enhanced multi-frame file, frames in shuffled order
               with their positions in the per-frame functional groups
  legacy/      the first NSMALL slices as one legacy multi-frame file: one ImagePositionPatient
               and SpacingBetweenSlices
  rle/         the first NSMALL slices, RLE Lossless compressed (decoded by GDCM)

Usage: make_dicom_series.py SAMPLE_MRI.nii.gz OUTDIR"""
import gzip
import json
import os
import random
import struct
import sys

import numpy as np
import pydicom
from pydicom.dataset import Dataset, FileMetaDataset
from pydicom.encaps import encapsulate
from pydicom.sequence import Sequence
from pydicom.uid import ExplicitVRLittleEndian, RLELossless, generate_uid

NSMALL = 12
GAP_AT = 5
UNEQUAL_AT = 7
SLOPE, INTERCEPT = 2.0, -10.0
ROW_SPACING, COL_SPACING, SLICE_SPACING = 1.2, 0.8, 1.5
# An oblique orientation (LPS): row direction (along a row, increasing column index) and column
# direction (down the rows), rotated 30 degrees about the patient's z axis, then tilted.
ROW_DIR = np.array([np.cos(np.pi / 6), np.sin(np.pi / 6), 0.0])
COL_DIR = np.array([-np.sin(np.pi / 6) * np.cos(0.2), np.cos(np.pi / 6) * np.cos(0.2), -np.sin(0.2)])
NORMAL = np.cross(ROW_DIR, COL_DIR)
FIRST = np.array([-100.25, -80.5, -60.75])
FRAME_OF_REFERENCE = generate_uid()


def read_nifti(path):
    raw = gzip.open(path, "rb").read()
    dims = struct.unpack("<8h", raw[40:56])
    datatype = struct.unpack("<h", raw[70:72])[0]
    vox_offset = int(struct.unpack("<f", raw[108:112])[0])
    assert datatype == 2, "expected uint8 voxels"
    nx, ny, nz = dims[1:4]
    return np.frombuffer(raw, dtype=np.uint8, count=nx * ny * nz, offset=vox_offset).reshape(nz, ny, nx)


def base_dataset(study, series_uid, description, number):
    ds = Dataset()
    ds.SOPClassUID = "1.2.840.10008.5.1.4.1.1.4"  # MR Image Storage
    ds.StudyInstanceUID = study
    ds.SeriesInstanceUID = series_uid
    ds.FrameOfReferenceUID = FRAME_OF_REFERENCE
    ds.Modality = "MR"
    ds.SeriesDescription = description
    ds.SeriesNumber = number
    ds.PatientName = "Test^Splinewave"
    ds.PatientID = "SW0001"
    ds.SamplesPerPixel = 1
    ds.PhotometricInterpretation = "MONOCHROME2"
    ds.BitsAllocated = 16
    ds.BitsStored = 16
    ds.HighBit = 15
    ds.PixelRepresentation = 0
    return ds


def save(ds, path, syntax=ExplicitVRLittleEndian):
    meta = FileMetaDataset()
    meta.MediaStorageSOPClassUID = ds.SOPClassUID
    meta.MediaStorageSOPInstanceUID = ds.SOPInstanceUID
    meta.TransferSyntaxUID = syntax
    ds.file_meta = meta
    ds.is_little_endian = True
    ds.is_implicit_VR = False
    ds.save_as(path, write_like_original=False)


def write_slices(folder, volume, series_uid, description, number, study, positions, names, syntax_at=None, rle=False):
    os.makedirs(folder, exist_ok=True)
    rows, cols = volume.shape[1], volume.shape[2]
    for k, (pos, name) in enumerate(zip(positions, names)):
        if pos is None:
            continue
        ds = base_dataset(study, series_uid, description, number)
        ds.SOPInstanceUID = generate_uid()
        ds.InstanceNumber = len(names) - k  # reversed on purpose: never the sort key
        ds.Rows, ds.Columns = rows, cols
        ds.PixelSpacing = [ROW_SPACING, COL_SPACING]
        ds.SliceThickness = SLICE_SPACING
        ds.ImageOrientationPatient = [float(round(x, 10)) for x in list(ROW_DIR) + list(COL_DIR)]
        ds.ImagePositionPatient = [float(round(x, 10)) for x in pos]
        ds.RescaleSlope = SLOPE
        ds.RescaleIntercept = INTERCEPT
        pixels = volume[k].astype("<u2").tobytes()
        if syntax_at == k:
            ds.PixelData = encapsulate([pixels])
            ds["PixelData"].VR = "OB"
            save(ds, os.path.join(folder, name), "1.2.840.10008.1.2.4.100")  # MPEG-2 MP@ML
        else:
            ds.PixelData = pixels
            ds["PixelData"].VR = "OW"
            if rle:
                meta = FileMetaDataset()
                meta.TransferSyntaxUID = ExplicitVRLittleEndian
                ds.file_meta = meta
                ds.is_little_endian, ds.is_implicit_VR = True, False
                ds.compress(RLELossless)
                save(ds, os.path.join(folder, name), RLELossless)
            else:
                save(ds, os.path.join(folder, name))


def positions_for(n):
    return [FIRST + k * SLICE_SPACING * NORMAL for k in range(n)]


def shuffled_names(n, rng):
    numbers = rng.sample(range(1000, 9999), n)
    return ["IM_%04d" % x for x in numbers]


def write_multiframe(path, volume, study):
    n, rows, cols = volume.shape
    order = list(range(n))
    random.Random(7).shuffle(order)
    ds = base_dataset(study, generate_uid(), "multi-frame", 9)
    ds.SOPClassUID = "1.2.840.10008.5.1.4.1.1.4.1"  # Enhanced MR Image Storage
    ds.SOPInstanceUID = generate_uid()
    ds.InstanceNumber = 1
    ds.Rows, ds.Columns = rows, cols
    ds.NumberOfFrames = n
    shared = Dataset()
    measures = Dataset()
    measures.PixelSpacing = [ROW_SPACING, COL_SPACING]
    measures.SliceThickness = SLICE_SPACING
    shared.PixelMeasuresSequence = Sequence([measures])
    orientation = Dataset()
    orientation.ImageOrientationPatient = [float(round(x, 10)) for x in list(ROW_DIR) + list(COL_DIR)]
    shared.PlaneOrientationSequence = Sequence([orientation])
    transform = Dataset()
    transform.RescaleSlope = SLOPE
    transform.RescaleIntercept = INTERCEPT
    transform.RescaleType = "US"
    shared.PixelValueTransformationSequence = Sequence([transform])
    ds.SharedFunctionalGroupsSequence = Sequence([shared])
    frames = []
    for k in order:
        item = Dataset()
        plane = Dataset()
        plane.ImagePositionPatient = [float(round(x, 10)) for x in FIRST + k * SLICE_SPACING * NORMAL]
        item.PlanePositionSequence = Sequence([plane])
        frames.append(item)
    ds.PerFrameFunctionalGroupsSequence = Sequence(frames)
    ds.PixelData = b"".join(volume[k].astype("<u2").tobytes() for k in order)
    ds["PixelData"].VR = "OW"
    save(ds, path)


def write_legacy_multiframe(path, volume, study):
    n, rows, cols = volume.shape
    ds = base_dataset(study, generate_uid(), "legacy multi-frame", 10)
    ds.SOPInstanceUID = generate_uid()
    ds.InstanceNumber = 1
    ds.Rows, ds.Columns = rows, cols
    ds.NumberOfFrames = n
    ds.PixelSpacing = [ROW_SPACING, COL_SPACING]
    ds.SpacingBetweenSlices = SLICE_SPACING
    ds.ImageOrientationPatient = [float(round(x, 10)) for x in list(ROW_DIR) + list(COL_DIR)]
    ds.ImagePositionPatient = [float(round(x, 10)) for x in FIRST]
    ds.RescaleSlope = SLOPE
    ds.RescaleIntercept = INTERCEPT
    ds.PixelData = volume.astype("<u2").tobytes()
    ds["PixelData"].VR = "OW"
    save(ds, path)


def main(mri_path, out):
    volume = read_nifti(mri_path)
    rng = random.Random(2026)
    study = generate_uid()
    n = volume.shape[0]
    uid = generate_uid()
    write_slices(os.path.join(out, "series"), volume, uid, "head T1", 3, study, positions_for(n), shuffled_names(n, rng))
    small = volume[:NSMALL]
    a, b = generate_uid(), generate_uid()
    write_slices(os.path.join(out, "two"), small, a, "first of two", 4, study, positions_for(NSMALL),
                 ["A_" + x for x in shuffled_names(NSMALL, rng)])
    write_slices(os.path.join(out, "two"), small[:5], b, "second of two", 5, study, positions_for(5),
                 ["B_" + x for x in shuffled_names(5, rng)])
    gap = positions_for(NSMALL)
    gap[GAP_AT] = None
    write_slices(os.path.join(out, "gap"), small, generate_uid(), "gap", 6, study, gap, shuffled_names(NSMALL, rng))
    unequal = positions_for(NSMALL)
    unequal[UNEQUAL_AT] = unequal[UNEQUAL_AT] + 0.6 * NORMAL
    write_slices(os.path.join(out, "unequal"), small, generate_uid(), "unequal", 7, study, unequal,
                 shuffled_names(NSMALL, rng))
    syntax_names = shuffled_names(NSMALL, rng)
    write_slices(os.path.join(out, "syntax"), small, generate_uid(), "syntax", 8, study, positions_for(NSMALL),
                 syntax_names, syntax_at=3)
    os.makedirs(os.path.join(out, "multiframe"), exist_ok=True)
    write_multiframe(os.path.join(out, "multiframe", "enhanced.dcm"), small, study)
    os.makedirs(os.path.join(out, "legacy"), exist_ok=True)
    write_legacy_multiframe(os.path.join(out, "legacy", "frames.dcm"), small, study)
    write_slices(os.path.join(out, "rle"), small, generate_uid(), "rle", 11, study, positions_for(NSMALL),
                 shuffled_names(NSMALL, rng), rle=True)
    with open(os.path.join(out, "README.txt"), "w") as f:  # a non-DICOM file the reader must skip
        f.write("test series written by make_dicom_series.py\n")
    print(json.dumps({
        "dims": [int(volume.shape[2]), int(volume.shape[1]), int(n)], "nsmall": NSMALL,
        "series_uid": uid, "two_uids": [a, b], "gap_at": GAP_AT, "unequal_at": UNEQUAL_AT,
        "slope": SLOPE, "intercept": INTERCEPT,
        "spacing": [COL_SPACING, ROW_SPACING, SLICE_SPACING],
        "row_dir": list(ROW_DIR), "col_dir": list(COL_DIR), "normal": list(NORMAL), "first": list(FIRST),
        "syntax_file": syntax_names[3]}))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
