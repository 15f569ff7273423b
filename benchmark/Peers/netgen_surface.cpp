// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

// Netgen 6.2 as a peer: the surface mesh of an OpenCASCADE model through nglib, which, unlike
// the Python binding of this version, hands the maximum size to the OCC meshing steps.
//
// Usage: afsm_peer_netgen MODEL H OUTPUT.off
// Exit 0 and OUTPUT written (atomically), or exit 3 with the reason on stderr.

#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

namespace nglib {
#define OCCGEOMETRY
#include <netgen/nglib.h>
} // namespace nglib

namespace {

std::string extension(const std::string& path) {
  const std::size_t dot = path.rfind('.');
  std::string e = dot == std::string::npos ? "" : path.substr(dot + 1);
  for (char& c : e)
    c = char(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

nglib::Ng_OCC_Geometry* load(const std::string& path) {
  const std::string e = extension(path);
  if (e == "step" || e == "stp")
    return nglib::Ng_OCC_Load_STEP(path.c_str());
  if (e == "iges" || e == "igs")
    return nglib::Ng_OCC_Load_IGES(path.c_str());
  if (e == "brep")
    return nglib::Ng_OCC_Load_BREP(path.c_str());
  return nullptr;
}

int fail(const std::string& model, const std::string& why) {
  std::cerr << "afsm_peer_netgen: " << model << ": " << why << "\n";
  return 3;
}

} // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "Usage: afsm_peer_netgen MODEL H OUTPUT.off\n";
    return 1;
  }
  const std::string model = argv[1], output = argv[3];
  const double h = std::atof(argv[2]);
  if (!(h > 0))
    return fail(model, "the size must be positive");
  nglib::Ng_Init();
  nglib::Ng_OCC_Geometry* geometry = load(model);
  if (!geometry)
    return fail(model, "nglib cannot load the model");
  nglib::Ng_Mesh* mesh = nglib::Ng_NewMesh();
  nglib::Ng_Meshing_Parameters mp;
  mp.maxh = h;
  mp.minh = 0;
  mp.optsurfmeshenable = 1;
  if (nglib::Ng_OCC_SetLocalMeshSize(geometry, mesh, &mp) != nglib::NG_OK)
    return fail(model, "Ng_OCC_SetLocalMeshSize failed");
  if (nglib::Ng_OCC_GenerateEdgeMesh(geometry, mesh, &mp) != nglib::NG_OK)
    return fail(model, "Ng_OCC_GenerateEdgeMesh failed");
  if (nglib::Ng_OCC_GenerateSurfaceMesh(geometry, mesh, &mp) != nglib::NG_OK)
    return fail(model, "Ng_OCC_GenerateSurfaceMesh failed");
  const int np = nglib::Ng_GetNP(mesh), nt = nglib::Ng_GetNSE(mesh);
  if (nt == 0)
    return fail(model, "no surface element");
  const std::string tmp = output + ".part";
  {
    std::ofstream os(tmp);
    os.precision(17);
    os << "OFF\n" << np << " " << nt << " 0\n";
    for (int i = 1; i <= np; ++i) {
      double x[3];
      nglib::Ng_GetPoint(mesh, i, x);
      os << x[0] << " " << x[1] << " " << x[2] << "\n";
    }
    for (int i = 1; i <= nt; ++i) {
      int p[8];
      const nglib::Ng_Surface_Element_Type type = nglib::Ng_GetSurfaceElement(mesh, i, p);
      const int n = type == nglib::NG_QUAD ? 4 : 3;
      os << n;
      for (int k = 0; k < n; ++k)
        os << " " << p[k] - 1;
      os << "\n";
    }
    if (!os) {
      std::remove(tmp.c_str());
      return fail(model, output + ": cannot write the mesh");
    }
  }
  if (std::rename(tmp.c_str(), output.c_str()) != 0)
    return fail(model, output + ": cannot write the mesh");
  return 0;
}
