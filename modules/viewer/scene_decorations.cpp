#include "scene_decorations.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCoordinate.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace vtloc::viewer {

namespace {

/// The axes' colours, x y z (documented in viewer.ini and the help).
constexpr unsigned char kAxisColors[3][3] = {{230, 0, 0}, {0, 170, 0}, {0, 0, 230}};

void text_style(vtkTextActor* t, const geometry::Vector3& color, int size) {
  vtkTextProperty* p = t->GetTextProperty();
  p->SetFontSize(size);
  p->SetColor(color.x(), color.y(), color.z());
  p->SetFontFamilyToCourier();
  p->BoldOn();
}

}  // namespace

SceneDecorations::SceneDecorations(vtkRenderer* renderer, const ViewerSettings& settings)
    : settings_(settings) {
  const StyleSettings& style = settings.style;
  const TableSettings& t = settings.table;
  const geometry::Vector3 half(0.5 * t.length, 0.5 * t.width, 0.0);
  const geometry::Vector3 origin = t.centre - half;
  const geometry::Vector3 p1 = t.centre + geometry::Vector3(half.x(), -half.y(), 0);
  const geometry::Vector3 p2 = t.centre + geometry::Vector3(-half.x(), half.y(), 0);
  table_source_->SetOrigin(origin.x(), origin.y(), origin.z());
  table_source_->SetPoint1(p1.x(), p1.y(), p1.z());
  table_source_->SetPoint2(p2.x(), p2.y(), p2.z());
  table_mapper_->SetInputConnection(table_source_->GetOutputPort());
  table_->SetMapper(table_mapper_);
  table_->GetProperty()->SetColor(t.color.x(), t.color.y(), t.color.z());
  table_->GetProperty()->SetAmbient(0.5);
  table_->GetProperty()->SetDiffuse(0.5);
  table_->GetProperty()->SetSpecular(0.0);
  table_->SetVisibility(t.show);
  renderer->AddActor(table_);

  // Axes: three coloured lines from the origin, unlit, labelled at their ends.
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetNumberOfComponents(3);
  points->InsertNextPoint(0, 0, 0);
  for (int i = 0; i < 3; ++i) {
    const geometry::Vector3 end = style.axes_length * geometry::Vector3::Unit(i);
    points->InsertNextPoint(end.data());
    const vtkIdType ids[2] = {0, i + 1};
    lines->InsertNextCell(2, ids);
    colors->InsertNextTypedTuple(kAxisColors[i]);
    const char* names[3] = {"x", "y", "z"};
    axis_labels_[i]->SetInput(names[i]);
    text_style(axis_labels_[i],
               geometry::Vector3(kAxisColors[i][0], kAxisColors[i][1], kAxisColors[i][2]) / 255.0,
               14);
    axis_labels_[i]->GetPositionCoordinate()->SetCoordinateSystemToWorld();
    const geometry::Vector3 at = 1.12 * end;
    axis_labels_[i]->GetPositionCoordinate()->SetValue(at.x(), at.y(), at.z());
    axis_labels_[i]->SetVisibility(style.axes);
    renderer->AddActor2D(axis_labels_[i]);
  }
  axes_data_->SetPoints(points);
  axes_data_->SetLines(lines);
  axes_data_->GetCellData()->SetScalars(colors);
  axes_mapper_->SetInputData(axes_data_);
  axes_mapper_->SetScalarModeToUseCellData();
  axes_->SetMapper(axes_mapper_);
  axes_->GetProperty()->SetLineWidth(3.0);
  axes_->GetProperty()->LightingOff();
  axes_->SetVisibility(style.axes);
  renderer->AddActor(axes_);

  bar_mapper_->SetInputData(bar_data_);
  bar_->SetMapper(bar_mapper_);
  bar_->GetProperty()->SetColor(style.text_color.x(), style.text_color.y(), style.text_color.z());
  bar_->GetProperty()->SetLineWidth(2.0);
  bar_->SetVisibility(0);
  renderer->AddActor2D(bar_);
  text_style(bar_label_, style.text_color, 13);
  bar_label_->GetTextProperty()->SetJustificationToCentered();
  bar_label_->SetVisibility(0);
  renderer->AddActor2D(bar_label_);

  text_style(info_, style.text_color, 13);
  info_->SetDisplayPosition(8, 8);
  info_->SetVisibility(0);
  renderer->AddActor2D(info_);
}

void SceneDecorations::update(const std::vector<std::string>& info, double target_distance) {
  const StyleSettings& style = settings_.style;
  const CameraSettings& cam = settings_.camera;
  std::string text;
  for (const auto& line : info) text += (text.empty() ? "" : "\n") + line;
  info_->SetInput(text.c_str());
  info_->SetVisibility(style.info && !text.empty());

  // The bar's length in pixels at the target's depth: the image's height spans
  // 2 d tan(fov / 2) metres there.
  const double metres_per_pixel =
      2.0 * target_distance * std::tan(cam.fov_deg * std::numbers::pi / 360.0) / cam.height;
  const double length = style.scale_length / metres_per_pixel;
  const bool bar = style.scale_bar && length >= 4 && length <= cam.width - 32;
  bar_->SetVisibility(bar);
  bar_label_->SetVisibility(bar);
  if (!bar) return;
  const double right = cam.width - 16.0, left = right - length, y = 16.0;
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  const double xy[6][2] = {{left, y},     {right, y},     {left, y - 5},
                           {left, y + 5}, {right, y - 5}, {right, y + 5}};
  for (const auto& p : xy) points->InsertNextPoint(p[0], p[1], 0.0);
  for (vtkIdType i = 0; i < 6; i += 2) {
    const vtkIdType ids[2] = {i, i + 1};
    lines->InsertNextCell(2, ids);
  }
  bar_data_->Initialize();
  bar_data_->SetPoints(points);
  bar_data_->SetLines(lines);
  bar_data_->Modified();
  char label[32];
  std::snprintf(label, sizeof label, "%g cm", 100.0 * style.scale_length);
  bar_label_->SetInput(label);
  bar_label_->SetDisplayPosition(static_cast<int>(0.5 * (left + right)), static_cast<int>(y + 8));
}

}  // namespace vtloc::viewer
