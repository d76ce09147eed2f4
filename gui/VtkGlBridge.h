// VtkGlBridge: the few raw OpenGL steps of drawing VTK into a framebuffer owned by Qt, kept in a
// translation unit of their own so vtk_glew.h (VTK's GL loader) never meets Qt's GL headers.
// See DESIGN.md "Qt6 and VTK on Debian 12".
#pragma once

class vtkGenericOpenGLRenderWindow;

namespace hairdig {

// With the Qt context current: reset and push VTK's GL state cache, set depth func GL_LEQUAL,
// Render(), blit VTK's display framebuffer (width x height pixels) into the draw framebuffer
// `targetFramebuffer` (QOpenGLWidget::defaultFramebufferObject()), and pop the state.
void renderVtkIntoFramebuffer(vtkGenericOpenGLRenderWindow* window, unsigned int targetFramebuffer, int width,
                              int height);

}  // namespace hairdig
