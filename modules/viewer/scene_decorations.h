#pragma once
// What helps to read the viewer's picture without being data: the table top, the root frame's
// axes (x red, y green, z blue, labelled), a scale bar with its length (bottom right; true at
// the depth of the camera's target, where the framed object is) and the info text (bottom
// left). Lives in the render thread, as every VTK object of SceneRenderer.
#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>

#include <string>
#include <vector>

#include "viewer_settings.h"

namespace vtloc::viewer {

class SceneDecorations {
 public:
  /// Adds its actors to `renderer` (which must outlive this object).
  SceneDecorations(vtkRenderer* renderer, const ViewerSettings& settings);

  /// Before a render: the corner's lines and the camera's distance to its target (m).
  void update(const std::vector<std::string>& info, double target_distance);

 private:
  const ViewerSettings& settings_;
  vtkNew<vtkPlaneSource> table_source_;
  vtkNew<vtkPolyDataMapper> table_mapper_;
  vtkNew<vtkActor> table_;
  vtkNew<vtkPolyData> axes_data_;
  vtkNew<vtkPolyDataMapper> axes_mapper_;
  vtkNew<vtkActor> axes_;
  vtkNew<vtkTextActor> axis_labels_[3];
  vtkNew<vtkPolyData> bar_data_;
  vtkNew<vtkPolyDataMapper2D> bar_mapper_;
  vtkNew<vtkActor2D> bar_;
  vtkNew<vtkTextActor> bar_label_;
  vtkNew<vtkTextActor> info_;
};

}  // namespace vtloc::viewer
