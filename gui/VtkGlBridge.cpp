// vtk_glew.h must come before any other GL header; no Qt header is included here.
#include <vtk_glew.h>

#include "gui/VtkGlBridge.h"

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkOpenGLState.h>

namespace hairdig {

void renderVtkIntoFramebuffer(vtkGenericOpenGLRenderWindow* window, unsigned int targetFramebuffer, int width,
                              int height) {
  vtkOpenGLState* state = window->GetState();
  state->Reset();
  state->Push();
  state->vtkglDepthFunc(GL_LEQUAL);
  window->Render();
  state->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, targetFramebuffer);
  window->BlitDisplayFramebuffer(0, 0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  state->Pop();
}

}  // namespace hairdig
