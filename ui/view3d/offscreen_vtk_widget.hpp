#pragma once
// A QWidget that shows what VTK renders in its own offscreen X window (see docs/vtk-in-qt6.md): VTK's Qt
// module is built for Qt5, so no VTK widget class is used. Mouse and wheel events go to a
// vtkGenericRenderWindowInteractor, whose renders only schedule a repaint.
//
// Create it only when x_display_available() says yes: VTK aborts the process without an X server.
#include <memory>

#include <QImage>
#include <QWidget>

class vtkRenderer;
class vtkRenderWindow;

namespace talus::ui {

class OffscreenVtkWidget : public QWidget {
    Q_OBJECT
  public:
    explicit OffscreenVtkWidget(QWidget* parent = nullptr);
    ~OffscreenVtkWidget() override;

    vtkRenderer* renderer() const;
    vtkRenderWindow* render_window() const;

    /// Coalesced: the scene is rendered once at the next paint, however many changes came before it.
    void request_render();
    /// Renders now and returns the picture (what tests and the benchmark look at).
    const QImage& render_now();
    const QImage& last_frame() const { return frame_; }

    QSize sizeHint() const override { return {800, 600}; }
    QSize minimumSizeHint() const override { return {200, 150}; }

  protected:
    void paintEvent(QPaintEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;

  private:
    struct Vtk;
    void copy_pixels();
    void forward_mouse(QMouseEvent* event, unsigned long vtk_event);

    std::unique_ptr<Vtk> vtk_;
    QImage frame_;
    bool render_pending_ = true;
};

}  // namespace talus::ui
