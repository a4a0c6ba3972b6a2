// The one bridge between Qt6 and VTK 9.1: a QOpenGLWidget that hosts a vtkGenericOpenGLRenderWindow (Debian 12's
// VTK Qt module is built for Qt5, docs/studio-vtk.md). VTK renders into its own framebuffer, which
// paintGL blits into the widget's; Qt mouse events drive a trackball-camera interactor.
#pragma once

#include <vtkSmartPointer.h>

#include <QImage>
#include <QOpenGLWidget>
#include <QPoint>
#include <QPointF>

class QSurface;
class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkObject;
class vtkRenderer;

namespace symskel::gui {

class VtkView : public QOpenGLWidget {
  Q_OBJECT

 public:
  explicit VtkView(QWidget* parent = nullptr);
  ~VtkView() override;

  /// OpenGL 3.2 core, depth 24, no multisampling. Must run before the QApplication is constructed.
  static void setDefaultSurfaceFormat();

  [[nodiscard]] vtkRenderer* renderer() const;
  [[nodiscard]] vtkGenericOpenGLRenderWindow* renderWindow() const;
  [[nodiscard]] vtkGenericRenderWindowInteractor* interactor() const;

  /// Re-renders the scene at the next paint (after changing actors, data or the camera).
  void scheduleRender();
  /// The rendered pixels of the view (renders first).
  [[nodiscard]] QImage grabImage();

  /// VTK display coordinates (device pixels, origin bottom left) of a widget position (logical pixels, origin top
  /// left).
  [[nodiscard]] QPointF toDisplay(const QPointF& widgetPosition) const;
  /// The widget position (logical pixels) of VTK display coordinates: the inverse of toDisplay.
  [[nodiscard]] QPointF fromDisplay(const QPointF& displayPosition) const;
  /// A left press that moves less than this (Manhattan length, logical pixels) before its release is a click.
  static constexpr int kClickSlop = 4;

 signals:
  /// A left click that did not drag (moved < kClickSlop), in VTK display coordinates (device pixels, origin bottom
  /// left).
  void clicked(const QPoint& displayPosition);

 protected:
  void initializeGL() override;
  void resizeGL(int width, int height) override;
  void paintGL() override;

  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void enterEvent(QEnterEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  void onMakeCurrent();
  void onIsCurrent(vtkObject* caller, unsigned long event, void* callData);
  void onFrame();
  void releaseGraphics();
  void setEventInformation(const QPointF& position, Qt::KeyboardModifiers modifiers, int repeat = 0);

  vtkSmartPointer<vtkGenericOpenGLRenderWindow> m_window;
  vtkSmartPointer<vtkRenderer> m_renderer;
  vtkSmartPointer<vtkGenericRenderWindowInteractor> m_interactor;
  QSurface* m_surface = nullptr;  ///< the offscreen surface Qt made the context current on
  bool m_inPaint = false;
  bool m_freshFrame = false;  ///< VTK rendered outside paintGL (interaction): paintGL only blits
  QPoint m_pressPosition;
  bool m_leftPressed = false;
};

}  // namespace symskel::gui
