#include "core/hdf5_io.hpp"

namespace regolith::core::h5 {

namespace {

template <class T>
void writeTyped(H5::Group& g, const std::string& name, const std::vector<T>& v,
                const H5::PredType& type) {
  const hsize_t dims[1] = {v.size()};
  H5::DataSpace space(1, dims);
  H5::DataSet ds = g.createDataSet(name, type, space);
  if (!v.empty()) ds.write(v.data(), type);
}

template <class T>
std::vector<T> readTyped(const H5::Group& g, const std::string& name, const H5::PredType& type) {
  H5::DataSet ds = g.openDataSet(name);
  hsize_t dims[1] = {0};
  ds.getSpace().getSimpleExtentDims(dims);
  std::vector<T> v(dims[0]);
  if (!v.empty()) ds.read(v.data(), type);
  return v;
}

}  // namespace

void writeArray(H5::Group& g, const std::string& name, const std::vector<double>& v) {
  writeTyped(g, name, v, H5::PredType::NATIVE_DOUBLE);
}
void writeArray(H5::Group& g, const std::string& name, const std::vector<std::uint32_t>& v) {
  writeTyped(g, name, v, H5::PredType::NATIVE_UINT32);
}
void writeArray(H5::Group& g, const std::string& name, const std::vector<std::uint64_t>& v) {
  writeTyped(g, name, v, H5::PredType::NATIVE_UINT64);
}
void writeArray(H5::Group& g, const std::string& name, const std::vector<std::int64_t>& v) {
  writeTyped(g, name, v, H5::PredType::NATIVE_INT64);
}
std::vector<double> readDoubles(const H5::Group& g, const std::string& name) {
  return readTyped<double>(g, name, H5::PredType::NATIVE_DOUBLE);
}
std::vector<std::uint32_t> readU32(const H5::Group& g, const std::string& name) {
  return readTyped<std::uint32_t>(g, name, H5::PredType::NATIVE_UINT32);
}
std::vector<std::uint64_t> readU64(const H5::Group& g, const std::string& name) {
  return readTyped<std::uint64_t>(g, name, H5::PredType::NATIVE_UINT64);
}

void writeAttribute(H5::H5Object& o, const std::string& name, double v) {
  o.createAttribute(name, H5::PredType::NATIVE_DOUBLE, H5::DataSpace(H5S_SCALAR))
      .write(H5::PredType::NATIVE_DOUBLE, &v);
}
void writeAttribute(H5::H5Object& o, const std::string& name, std::int64_t v) {
  o.createAttribute(name, H5::PredType::NATIVE_INT64, H5::DataSpace(H5S_SCALAR))
      .write(H5::PredType::NATIVE_INT64, &v);
}
void writeAttribute(H5::H5Object& o, const std::string& name, const std::string& v) {
  H5::StrType type(H5::PredType::C_S1, H5T_VARIABLE);
  o.createAttribute(name, type, H5::DataSpace(H5S_SCALAR)).write(type, v);
}
double readDoubleAttribute(const H5::H5Object& o, const std::string& name) {
  double v = 0;
  o.openAttribute(name).read(H5::PredType::NATIVE_DOUBLE, &v);
  return v;
}
std::int64_t readIntAttribute(const H5::H5Object& o, const std::string& name) {
  std::int64_t v = 0;
  o.openAttribute(name).read(H5::PredType::NATIVE_INT64, &v);
  return v;
}
std::string readStringAttribute(const H5::H5Object& o, const std::string& name) {
  H5::Attribute a = o.openAttribute(name);
  std::string v;
  a.read(a.getStrType(), v);
  return v;
}

}  // namespace regolith::core::h5
