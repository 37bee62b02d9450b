// Fuzz target: an OFF mesh file's bytes, as the loader reads one a scene names.
#include "mesh_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return versor::fuzz::fuzzMesh(data, size, versor::io::MeshFormat::Off, "fuzz.off");
}
