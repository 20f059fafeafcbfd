#pragma once
// VTK XML RectilinearGrid files (.vtr), as written by ParaView and vtkXMLRectilinearGridWriter.
// See docs/formats/vtk-xml.md.
#include <filesystem>
#include <string>

#include "field/ScalarField.h"

namespace voxsurf {

/// Reads one point-data array of a single-piece .vtr file as a ScalarField (values stored as
/// float, coordinates as double). With an empty `arrayName` the array named by PointData's
/// Scalars attribute is read, else the first single-component point array.
///
/// Supported: byte_order LittleEndian/BigEndian, header_type UInt32/UInt64, no compressor or
/// vtkZLibDataCompressor, DataArray types Int8..UInt64/Float32/Float64, formats ascii, binary
/// (inline base64) and appended (raw or base64).
///
/// Throws InputError whose message starts with the file path and says what is wrong and how
/// to fix it: not a RectilinearGrid, several pieces, missing or miscounted coordinates, data
/// counts that do not match the Extent (lying headers), truncated data, bad base64, failed
/// decompression, unsupported types or compressors, arrays with more than one component.
ScalarField readVtr(const std::filesystem::path& file, const std::string& arrayName = "");

}  // namespace voxsurf
