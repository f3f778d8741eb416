#pragma once
// Thin helpers over the HDF5 C++ API for flat arrays and scalar attributes.
#include <cstdint>
#include <string>
#include <vector>

#include <H5Cpp.h>

namespace regolith::core::h5 {

void writeArray(H5::Group& g, const std::string& name, const std::vector<double>& v);
void writeArray(H5::Group& g, const std::string& name, const std::vector<std::uint32_t>& v);
void writeArray(H5::Group& g, const std::string& name, const std::vector<std::uint64_t>& v);
void writeArray(H5::Group& g, const std::string& name, const std::vector<std::int64_t>& v);
std::vector<double> readDoubles(const H5::Group& g, const std::string& name);
std::vector<std::uint32_t> readU32(const H5::Group& g, const std::string& name);
std::vector<std::uint64_t> readU64(const H5::Group& g, const std::string& name);

void writeAttribute(H5::H5Object& o, const std::string& name, double v);
void writeAttribute(H5::H5Object& o, const std::string& name, std::int64_t v);
void writeAttribute(H5::H5Object& o, const std::string& name, const std::string& v);
double readDoubleAttribute(const H5::H5Object& o, const std::string& name);
std::int64_t readIntAttribute(const H5::H5Object& o, const std::string& name);
std::string readStringAttribute(const H5::H5Object& o, const std::string& name);

}  // namespace regolith::core::h5
