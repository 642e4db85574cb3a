#pragma once
// The printed face of a safety sign as an RGB image (OSHA-style header band and body text),
// drawn with VTK's FreeType text renderer. Used as a texture by the camera renderer.
#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include "robot/sim/scene.hpp"

namespace sitewalk::robot::sim {

vtkSmartPointer<vtkImageData> renderSignImage(const PrintedFace& face, int width_px);

}  // namespace sitewalk::robot::sim
