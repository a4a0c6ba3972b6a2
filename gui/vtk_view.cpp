#include "vtk_view.h"

#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>

#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QSurfaceFormat>
#include <QWheelEvent>

#include <cmath>

namespace symskel::gui {

void VtkView::setDefaultSurfaceFormat() {
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
  format.setRedBufferSize(8);
  format.setGreenBufferSize(8);
  format.setBlueBufferSize(8);
  format.setAlphaBufferSize(8);
  format.setDepthBufferSize(24);
  format.setStencilBufferSize(0);
  format.setSamples(0);
  QSurfaceFormat::setDefaultFormat(format);
}

VtkView::VtkView(QWidget* parent) : QOpenGLWidget(parent) {
  m_window = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  m_renderer = vtkSmartPointer<vtkRenderer>::New();
  m_window->AddRenderer(m_renderer);
  // VTK's default 8x multisampling halves the frame rate on software GL.
  m_window->SetMultiSamples(0);
  m_window->SetReadyForRendering(false);
  m_window->SetFrameBlitModeToNoBlit();

  m_interactor = vtkSmartPointer<vtkGenericRenderWindowInteractor>::New();
  m_interactor->SetRenderWindow(m_window);
  m_interactor->SetInteractorStyle(vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New());
  m_interactor->Initialize();

  m_window->AddObserver(vtkCommand::WindowMakeCurrentEvent, this, &VtkView::onMakeCurrent);
  m_window->AddObserver(vtkCommand::WindowIsCurrentEvent, this, &VtkView::onIsCurrent);
  m_window->AddObserver(vtkCommand::WindowFrameEvent, this, &VtkView::onFrame);

  // Keys go through the main window's actions only: VTK's one-letter bindings ('3' stereo, 'w' wireframe,
  // 'e' exit) would surprise users.
  setFocusPolicy(Qt::ClickFocus);
  setMinimumSize(160, 120);
}

VtkView::~VtkView() {
  releaseGraphics();
  // ~QOpenGLWidget destroys the context after this destructor, and the context's aboutToBeDestroyed would then
  // call releaseGraphics on an object that is no longer a VtkView (UBSan: downcast of a QOpenGLWidget).
  if (context() != nullptr) disconnect(context(), nullptr, this, nullptr);
  m_window->RemoveAllObservers();
}

vtkRenderer* VtkView::renderer() const { return m_renderer; }
vtkGenericOpenGLRenderWindow* VtkView::renderWindow() const { return m_window; }
vtkGenericRenderWindowInteractor* VtkView::interactor() const { return m_interactor; }

void VtkView::releaseGraphics() {
  if (context() == nullptr || !m_window) return;
  makeCurrent();
  m_window->Finalize();
  m_window->SetReadyForRendering(false);
  doneCurrent();
}

void VtkView::initializeGL() {
  m_surface = context()->surface();
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &VtkView::releaseGraphics, Qt::UniqueConnection);
  m_window->SetOwnContext(false);
  m_window->SetReadyForRendering(true);
  m_window->OpenGLInitContext();
  const QSize device = size() * devicePixelRatioF();
  m_window->SetSize(device.width(), device.height());
  m_interactor->SetSize(device.width(), device.height());
}

void VtkView::resizeGL(int /*width*/, int /*height*/) {
  const QSize device = size() * devicePixelRatioF();
  m_window->SetSize(device.width(), device.height());
  m_interactor->SetSize(device.width(), device.height());
  m_freshFrame = false;
}

void VtkView::paintGL() {
  m_inPaint = true;
  vtkOpenGLState* state = m_window->GetState();
  state->Reset();
  state->Push();
  // Qt leaves GL_LESS; VTK's passes expect GL_LEQUAL.
  state->vtkglDepthFunc(GL_LEQUAL);
  if (!m_freshFrame) m_window->Render();
  m_freshFrame = false;
  state->Pop();

  const QSize device = size() * devicePixelRatioF();
  state->PushFramebufferBindings();
  state->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
  m_window->BlitDisplayFramebuffer(0, 0, 0, device.width(), device.height(), 0, 0, device.width(), device.height(),
                                   GL_COLOR_BUFFER_BIT, GL_NEAREST);
  state->PopFramebufferBindings();

  // An opaque widget: the compositor must not show through where VTK wrote alpha < 1.
  QOpenGLFunctions* gl = context()->functions();
  gl->glBindFramebuffer(GL_FRAMEBUFFER, defaultFramebufferObject());
  gl->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  gl->glClearColor(0, 0, 0, 1);
  gl->glClear(GL_COLOR_BUFFER_BIT);
  gl->glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  state->ResetGLColorMaskState();
  state->ResetGLClearColorState();
  state->ResetFramebufferBindings();
  m_inPaint = false;
}

void VtkView::scheduleRender() {
  m_freshFrame = false;
  update();
}

QImage VtkView::grabImage() {
  m_freshFrame = false;
  return grabFramebuffer();
}

void VtkView::onMakeCurrent() {
  // Not QOpenGLWidget::makeCurrent(): it rebinds Qt's framebuffer behind VTK's state cache and VTK then draws
  // into Qt's FBO (a silently blank picture).
  if (context() != nullptr && QOpenGLContext::currentContext() != context() && m_surface != nullptr)
    context()->makeCurrent(m_surface);
}

void VtkView::onIsCurrent(vtkObject* /*caller*/, unsigned long /*event*/, void* callData) {
  *static_cast<bool*>(callData) = context() != nullptr && QOpenGLContext::currentContext() == context();
}

void VtkView::onFrame() {
  // A render outside paintGL (interaction, picking): its frame is in VTK's buffer, paintGL only blits it.
  if (m_inPaint) return;
  m_freshFrame = true;
  update();
}

QPointF VtkView::toDisplay(const QPointF& widgetPosition) const {
  const double ratio = devicePixelRatioF();
  return {widgetPosition.x() * ratio, (height() - 1 - widgetPosition.y()) * ratio};
}

QPointF VtkView::fromDisplay(const QPointF& displayPosition) const {
  const double ratio = devicePixelRatioF();
  return {displayPosition.x() / ratio, height() - 1 - displayPosition.y() / ratio};
}

void VtkView::setEventInformation(const QPointF& position, Qt::KeyboardModifiers modifiers, int repeat) {
  const double ratio = devicePixelRatioF();
  m_interactor->SetEventInformationFlipY(
      static_cast<int>(std::lround(position.x() * ratio)), static_cast<int>(std::lround(position.y() * ratio)),
      (modifiers & Qt::ControlModifier) ? 1 : 0, (modifiers & Qt::ShiftModifier) ? 1 : 0, 0, repeat);
  m_interactor->SetAltKey((modifiers & Qt::AltModifier) ? 1 : 0);
}

namespace {

unsigned long pressEvent(Qt::MouseButton button) {
  switch (button) {
    case Qt::LeftButton:
      return vtkCommand::LeftButtonPressEvent;
    case Qt::MiddleButton:
      return vtkCommand::MiddleButtonPressEvent;
    case Qt::RightButton:
      return vtkCommand::RightButtonPressEvent;
    default:
      return vtkCommand::NoEvent;
  }
}

unsigned long releaseEvent(Qt::MouseButton button) {
  switch (button) {
    case Qt::LeftButton:
      return vtkCommand::LeftButtonReleaseEvent;
    case Qt::MiddleButton:
      return vtkCommand::MiddleButtonReleaseEvent;
    case Qt::RightButton:
      return vtkCommand::RightButtonReleaseEvent;
    default:
      return vtkCommand::NoEvent;
  }
}

}  // namespace

void VtkView::mousePressEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton) {
    m_pressPosition = event->position().toPoint();
    m_leftPressed = true;
  }
  const unsigned long vtkEvent = pressEvent(event->button());
  if (vtkEvent == vtkCommand::NoEvent) return;
  setEventInformation(event->position(), event->modifiers());
  m_interactor->InvokeEvent(vtkEvent, event);
}

void VtkView::mouseDoubleClickEvent(QMouseEvent* event) {
  const unsigned long vtkEvent = pressEvent(event->button());
  if (vtkEvent == vtkCommand::NoEvent) return;
  setEventInformation(event->position(), event->modifiers(), 1);
  m_interactor->InvokeEvent(vtkEvent, event);
}

void VtkView::mouseReleaseEvent(QMouseEvent* event) {
  const unsigned long vtkEvent = releaseEvent(event->button());
  if (vtkEvent != vtkCommand::NoEvent) {
    setEventInformation(event->position(), event->modifiers());
    m_interactor->InvokeEvent(vtkEvent, event);
  }
  if (event->button() == Qt::LeftButton && m_leftPressed) {
    m_leftPressed = false;
    if ((event->position().toPoint() - m_pressPosition).manhattanLength() < kClickSlop)
      emit clicked(toDisplay(event->position()).toPoint());
  }
}

void VtkView::mouseMoveEvent(QMouseEvent* event) {
  setEventInformation(event->position(), event->modifiers());
  m_interactor->InvokeEvent(vtkCommand::MouseMoveEvent, event);
}

void VtkView::wheelEvent(QWheelEvent* event) {
  setEventInformation(event->position(), event->modifiers());
  const int delta = event->angleDelta().y();
  if (delta > 0) m_interactor->InvokeEvent(vtkCommand::MouseWheelForwardEvent, event);
  if (delta < 0) m_interactor->InvokeEvent(vtkCommand::MouseWheelBackwardEvent, event);
  event->accept();
}

void VtkView::enterEvent(QEnterEvent* event) {
  setEventInformation(event->position(), event->modifiers());
  m_interactor->InvokeEvent(vtkCommand::EnterEvent, event);
}

void VtkView::leaveEvent(QEvent* event) { m_interactor->InvokeEvent(vtkCommand::LeaveEvent, event); }

}  // namespace symskel::gui
