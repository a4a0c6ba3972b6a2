// The main window's file kinds and dialog filters, shared by its parts (main_window.cpp: files and sessions;
// main_window_menus.cpp: the menus and tool bars; main_window_exports.cpp: exports and parameter files).
#pragma once

#include <QFileInfo>
#include <QObject>
#include <QString>

namespace symskel::gui {

enum class FileKind { Cloud, Skeleton, SurfaceMap, Truth, Session };

// Formats only a skeleton reader accepts; OBJ and PLY hold clouds (or meshes) unless opened as skeletons.
inline FileKind kindOf(const QString& path) {
  const QString name = QFileInfo(path).fileName().toLower();
  if (name.endsWith(".symskel")) return FileKind::Session;
  for (const char* suffix :
       {".cg", ".tgf", ".swc", ".skeleton", ".skel", ".polylines.txt", ".joints.csv", ".joints.json"}) {
    if (name.endsWith(QLatin1String(suffix))) return FileKind::Skeleton;
  }
  if (name.endsWith(".map") || name.endsWith(".map.txt")) return FileKind::SurfaceMap;
  if (name.endsWith(".vts")) return FileKind::Truth;  // TOSCA/BCICP ground truth (X.vts, X.sym.vts)
  return FileKind::Cloud;
}

inline const QString kCloudFilter = QObject::tr(
    "Point clouds and meshes (*.ply *.xyz *.pts *.txt *.csv *.pcd *.off *.noff *.coff *.obj *.stl);;All files (*)");
inline const QString kSkeletonFilter = QObject::tr(
    "Skeletons (*.cg *.obj *.ply *.txt *.polylines.txt *.swc *.tgf *.skeleton *.skel *.csv *.json);;All files (*)");
inline const QString kSessionFilter = QObject::tr("SymSkel sessions (*.symskel)");
inline const QString kTruthFilter = QObject::tr("Ground-truth symmetric maps (*.vts *.txt);;All files (*)");

}  // namespace symskel::gui
