#include "view3d/platform_scene.hpp"

#include <algorithm>
#include <array>
#include <numbers>

#include <Eigen/Geometry>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCoordinate.h>
#include <vtkCylinderSource.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

namespace talus::ui {

namespace {

using Affine = Eigen::Affine3d;
using Rgb = std::array<double, 3>;

constexpr Rgb kBaseColour{0.42, 0.45, 0.50};
constexpr Rgb kMetal{0.78, 0.80, 0.83};
constexpr Rgb kJointColour{0.25, 0.27, 0.30};
constexpr Rgb kPlatformColour{0.30, 0.52, 0.78};
constexpr Rgb kInvalidColour{0.86, 0.12, 0.12};
constexpr Rgb kFootColour{0.93, 0.78, 0.66};
constexpr Rgb kGhostColour{0.20, 0.85, 0.85};
constexpr Rgb kEnvelopeColour{0.55, 0.70, 1.00};
// The ankle's axis: a colour no other part has, so that the marker and its neutral place read as a pair.
constexpr Rgb kAnkleAxisColour{0.80, 0.20, 0.70};

// Sizes of the parts that the profile does not give, in metres: a stylised adult foot and joints. The toes
// point along -x: then a positive rotation about y (dorsiflexion in pose.hpp) lifts them, as it must.
constexpr double kFootHeelX = 0.06;
constexpr double kFootToeX = -0.18;
constexpr double kFootHalfWidth = 0.045;
constexpr double kFootSoleHalfThickness = 0.015;
constexpr double kPlatformThickness = 0.01;

vtkSmartPointer<vtkActor> make_actor(vtkAlgorithm* source, const Rgb& colour, vtkRenderer* renderer) {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(source->GetOutputPort());
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
    actor->GetProperty()->SetSpecular(0.3);
    actor->GetProperty()->SetSpecularPower(20);
    renderer->AddActor(actor);
    return actor;
}

void paint(vtkActor* actor, const Rgb& colour) {
    actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
}

void place(vtkActor* actor, const Affine& transform) {
    vtkNew<vtkMatrix4x4> matrix;
    for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 4; ++c) {
            matrix->SetElement(r, c, transform.matrix()(r, c));
        }
    }
    actor->SetUserMatrix(matrix);
}

/// The unit cylinder (radius 1, height 1, along y, centred) stretched between two points.
Affine segment(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double radius_m) {
    const Eigen::Vector3d axis = to - from;
    const double length = std::max(axis.norm(), 1e-6);
    const Eigen::Quaterniond turn = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitY(), axis);
    return Eigen::Translation3d(0.5 * (from + to)) * turn * Eigen::Scaling(radius_m, length, radius_m);
}

/// The unit sphere scaled to a ball or an ellipsoid.
Affine ball(const Eigen::Vector3d& centre, const Eigen::Vector3d& half_axes) {
    return Eigen::Translation3d(centre) * Eigen::Scaling(half_axes);
}

/// A thin disc in the xy plane of a frame (the unit cylinder turned from y to z).
Affine disc(const Affine& frame, double radius_m, double thickness_m, double centre_z_m) {
    return frame * Eigen::Translation3d(0, 0, centre_z_m) *
           Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitX()) *
           Eigen::Scaling(radius_m, thickness_m, radius_m);
}

Rgb mix(const Rgb& a, const Rgb& b, double t) {
    return {a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t};
}

/// Green in the middle of the stroke, amber as a stop nears, red at or beyond it.
Rgb stroke_colour(double stroke_fraction) {
    constexpr Rgb red{0.88, 0.16, 0.12};
    constexpr Rgb amber{0.96, 0.70, 0.10};
    constexpr Rgb green{0.20, 0.72, 0.32};
    const double margin = stroke_margin(stroke_fraction);
    if (margin <= 0.0) {
        return red;
    }
    const double t = std::clamp(margin / 0.25, 0.0, 1.0);
    return t < 0.5 ? mix(red, amber, t * 2.0) : mix(amber, green, (t - 0.5) * 2.0);
}

struct LegActors {
    vtkSmartPointer<vtkActor> housing;
    vtkSmartPointer<vtkActor> rod;
    vtkSmartPointer<vtkActor> base_joint;
    vtkSmartPointer<vtkActor> platform_joint;
};

}  // namespace

struct PlatformScene::Parts {
    vtkRenderer* renderer = nullptr;
    vtkNew<vtkCylinderSource> cylinder;
    vtkNew<vtkSphereSource> sphere;
    vtkSmartPointer<vtkActor> base, strut, pivot, platform, sole, ankle, shin, big_toe;
    vtkSmartPointer<vtkActor> ghost_platform, ghost_sole;
    std::array<LegActors, 3> legs;
    vtkSmartPointer<vtkActor> ankle_axis, ankle_axis_neutral, ankle_shift_line;
    vtkNew<vtkTextActor> ankle_shift_label;
    vtkNew<vtkPolyData> envelope_points;
    vtkSmartPointer<vtkActor> envelope;
    vtkNew<vtkTextActor> verdict;
    vtkNew<vtkTextActor> foot_name;
    // 2D text at a projected world point: drawn over the scene, never hidden behind the foot.
    vtkNew<vtkTextActor> medial_label, lateral_label;
    kinematics::FootSide side = kinematics::FootSide::kRight;
    kinematics::Mechanism mechanism;
    double housing_length_m = 0.1;
    double platform_radius_m = 0.1;
};

PlatformScene::PlatformScene(vtkRenderer* renderer) : parts_(std::make_unique<Parts>()) {
    auto& p = *parts_;
    p.renderer = renderer;
    p.cylinder->SetRadius(1.0);
    p.cylinder->SetHeight(1.0);
    p.cylinder->SetResolution(40);
    p.sphere->SetRadius(1.0);
    p.sphere->SetThetaResolution(28);
    p.sphere->SetPhiResolution(20);

    p.base = make_actor(p.cylinder, kBaseColour, renderer);
    p.strut = make_actor(p.cylinder, kMetal, renderer);
    p.pivot = make_actor(p.sphere, kJointColour, renderer);
    p.platform = make_actor(p.cylinder, kPlatformColour, renderer);
    p.sole = make_actor(p.sphere, kFootColour, renderer);
    p.ankle = make_actor(p.sphere, kFootColour, renderer);
    p.shin = make_actor(p.cylinder, kFootColour, renderer);
    p.big_toe = make_actor(p.sphere, kFootColour, renderer);
    for (auto& leg : p.legs) {
        leg.housing = make_actor(p.cylinder, kMetal, renderer);
        leg.rod = make_actor(p.cylinder, kMetal, renderer);
        leg.base_joint = make_actor(p.sphere, kJointColour, renderer);
        leg.platform_joint = make_actor(p.sphere, kJointColour, renderer);
    }
    // The ankle's axis lies inside the drawn ankle, which moves with the platform: the ankle and the shin are
    // translucent so that the marker shows through them.
    p.ankle->GetProperty()->SetOpacity(0.55);
    p.shin->GetProperty()->SetOpacity(0.55);
    p.ankle_axis = make_actor(p.sphere, kAnkleAxisColour, renderer);
    p.ankle_axis_neutral = make_actor(p.sphere, kAnkleAxisColour, renderer);
    p.ankle_axis_neutral->GetProperty()->SetOpacity(0.45);
    p.ankle_shift_line = make_actor(p.cylinder, kAnkleAxisColour, renderer);
    for (vtkActor* marker : {p.ankle_axis.Get(), p.ankle_axis_neutral.Get(), p.ankle_shift_line.Get()}) {
        marker->VisibilityOff();  // until there is a pose to mark it for
    }
    p.ankle_shift_label->GetTextProperty()->SetFontSize(14);
    p.ankle_shift_label->GetTextProperty()->SetColor(kAnkleAxisColour[0] * 0.7, kAnkleAxisColour[1] * 0.7,
                                                     kAnkleAxisColour[2] * 0.7);
    p.ankle_shift_label->GetTextProperty()->SetBackgroundColor(1.0, 1.0, 1.0);
    p.ankle_shift_label->GetTextProperty()->SetBackgroundOpacity(0.8);
    p.ankle_shift_label->GetPositionCoordinate()->SetCoordinateSystemToWorld();
    renderer->AddViewProp(p.ankle_shift_label);
    p.ghost_platform = make_actor(p.cylinder, kGhostColour, renderer);
    p.ghost_sole = make_actor(p.sphere, kGhostColour, renderer);
    for (vtkActor* ghost : {p.ghost_platform.Get(), p.ghost_sole.Get()}) {
        ghost->GetProperty()->SetOpacity(0.35);
        ghost->VisibilityOff();
    }

    vtkNew<vtkPoints> no_points;
    p.envelope_points->SetPoints(no_points);
    vtkNew<vtkCellArray> no_vertices;
    p.envelope_points->SetVerts(no_vertices);
    vtkNew<vtkPolyDataMapper> envelope_mapper;
    envelope_mapper->SetInputData(p.envelope_points);
    p.envelope = vtkSmartPointer<vtkActor>::New();
    p.envelope->SetMapper(envelope_mapper);
    paint(p.envelope, kEnvelopeColour);
    p.envelope->GetProperty()->SetPointSize(2.0);
    p.envelope->GetProperty()->SetOpacity(0.55);
    p.envelope->VisibilityOff();
    renderer->AddActor(p.envelope);

    p.verdict->GetTextProperty()->SetFontSize(18);
    p.verdict->GetTextProperty()->SetBold(true);
    p.verdict->SetPosition(12, 12);
    renderer->AddViewProp(p.verdict);
    p.foot_name->GetTextProperty()->SetFontSize(16);
    p.foot_name->GetTextProperty()->SetBold(true);
    p.foot_name->GetTextProperty()->SetColor(0.25, 0.25, 0.30);
    p.foot_name->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    p.foot_name->GetPositionCoordinate()->SetValue(0.02, 0.93);
    renderer->AddViewProp(p.foot_name);
    for (vtkTextActor* label : {p.medial_label.Get(), p.lateral_label.Get()}) {
        label->GetTextProperty()->SetFontSize(14);
        label->GetTextProperty()->SetColor(0.15, 0.15, 0.20);
        // On a light patch: the label may fall on the dark platform or on the foot.
        label->GetTextProperty()->SetBackgroundColor(1.0, 1.0, 1.0);
        label->GetTextProperty()->SetBackgroundOpacity(0.8);
        label->GetTextProperty()->SetJustificationToCentered();
        label->GetTextProperty()->SetVerticalJustificationToCentered();
        label->GetPositionCoordinate()->SetCoordinateSystemToWorld();
        renderer->AddViewProp(label);
    }

    renderer->SetBackground(0.96, 0.97, 0.98);
    renderer->SetBackground2(0.80, 0.85, 0.90);
    renderer->GradientBackgroundOn();
}

PlatformScene::~PlatformScene() = default;

Eigen::Vector3d PlatformScene::toe_on_platform_m() const {
    return {kFootToeX, 0.0, kPlatformThickness / 2 + kFootSoleHalfThickness};
}

void PlatformScene::set_mechanism(const kinematics::Mechanism& mechanism) {
    auto& p = *parts_;
    p.mechanism = mechanism;
    // A real actuator's housing is about as long as the retracted actuator; the rod is what extends.
    p.housing_length_m = 0.8 * mechanism.stroke_min_m;
    p.platform_radius_m = 1.15 * mechanism.platform_joints_m.colwise().norm().maxCoeff();
    const double base_radius = 1.25 * mechanism.base_joints_m.colwise().norm().maxCoeff();
    place(p.base, disc(Affine::Identity(), base_radius, 0.012, -0.006));
    place(p.strut, segment(Eigen::Vector3d::Zero(), mechanism.pivot_m, 0.012));
    place(p.pivot, ball(mechanism.pivot_m, Eigen::Vector3d::Constant(0.02)));
    apply_camera(CameraPreset::kFreeOrbit);
}

void PlatformScene::show_pose(const PlatformFrame& frame, const std::string& verdict, bool verdict_good) {
    auto& p = *parts_;
    const bool valid = frame.check.valid();
    p.verdict->SetInput(verdict.c_str());
    p.verdict->GetTextProperty()->SetColor(verdict_good ? 0.10 : kInvalidColour[0],
                                           verdict_good ? 0.35 : kInvalidColour[1],
                                           verdict_good ? 0.15 : kInvalidColour[2]);
    paint(p.platform, valid ? kPlatformColour : kInvalidColour);
    if (!frame.finite) {
        return;  // a NaN pose has no geometry: keep the last one drawn, in red, with the reason
    }
    const Affine on_platform = Eigen::Translation3d(frame.pivot_m) * Eigen::Quaterniond(frame.rotation);
    place(p.platform, disc(on_platform, p.platform_radius_m, kPlatformThickness, 0.0));
    const double sole_z = kPlatformThickness / 2 + kFootSoleHalfThickness;
    const double half_length = (kFootHeelX - kFootToeX) / 2;
    place(p.sole, on_platform * ball({kFootToeX + half_length, 0, sole_z},
                                     {half_length, kFootHalfWidth, kFootSoleHalfThickness}));
    place(p.ankle, on_platform * ball({0, 0, sole_z + 0.04}, {0.045, 0.04, 0.045}));
    place(p.shin, on_platform * segment({0, 0, sole_z + 0.05}, {0, 0, sole_z + 0.15}, 0.035));
    // The big toe on the medial side says which foot this is; the labels float beside the forefoot, above
    // the plate so that neither the foot nor the platform hides them.
    const double medial_y = p.side == kinematics::FootSide::kRight ? -1.0 : 1.0;
    place(p.big_toe,
          on_platform * ball({kFootToeX + 0.03, medial_y * 0.028, sole_z + 0.016}, {0.032, 0.022, 0.02}));
    const Eigen::Vector3d medial_at = on_platform * Eigen::Vector3d(-0.12, medial_y * 0.15, sole_z + 0.02);
    const Eigen::Vector3d lateral_at = on_platform * Eigen::Vector3d(-0.12, -medial_y * 0.15, sole_z + 0.02);
    p.medial_label->GetPositionCoordinate()->SetValue(medial_at.x(), medial_at.y(), medial_at.z());
    p.lateral_label->GetPositionCoordinate()->SetValue(lateral_at.x(), lateral_at.y(), lateral_at.z());
    for (std::size_t i = 0; i < 3; ++i) {
        const LegFrame& leg = frame.legs[i];
        LegActors& actors = p.legs[i];
        const Eigen::Vector3d along = (leg.platform_joint_m - leg.base_joint_m).normalized();
        const Eigen::Vector3d housing_end =
            leg.base_joint_m + along * std::min(p.housing_length_m, 0.95 * leg.length_m);
        place(actors.housing, segment(leg.base_joint_m, housing_end, 0.017));
        place(actors.rod, segment(housing_end - along * 0.01, leg.platform_joint_m, 0.008));
        place(actors.base_joint, ball(leg.base_joint_m, Eigen::Vector3d::Constant(0.015)));
        place(actors.platform_joint, ball(leg.platform_joint_m, Eigen::Vector3d::Constant(0.012)));
        paint(actors.housing, stroke_colour(leg.stroke_fraction));
    }
}

void PlatformScene::set_foot(kinematics::FootSide side, const std::string& foot_name,
                             const std::string& medial, const std::string& lateral) {
    auto& p = *parts_;
    p.side = side;
    p.foot_name->SetInput(foot_name.c_str());
    p.medial_label->SetInput(medial.c_str());
    p.lateral_label->SetInput(lateral.c_str());
}

void PlatformScene::show_ankle_axis(const Eigen::Vector3d& neutral_m, const Eigen::Vector3d& displaced_m,
                                    const std::string& label) {
    auto& p = *parts_;
    const bool finite = neutral_m.allFinite() && displaced_m.allFinite();
    for (vtkActor* marker : {p.ankle_axis.Get(), p.ankle_axis_neutral.Get()}) {
        marker->SetVisibility(finite);
    }
    // A little larger than a joint, so that it reads through the translucent ankle.
    place(p.ankle_axis, ball(displaced_m, Eigen::Vector3d::Constant(0.011)));
    place(p.ankle_axis_neutral, ball(neutral_m, Eigen::Vector3d::Constant(0.011)));
    const bool apart = finite && (displaced_m - neutral_m).norm() > 1e-4;
    p.ankle_shift_line->SetVisibility(apart);
    if (apart) {
        place(p.ankle_shift_line, segment(neutral_m, displaced_m, 0.003));
    }
    p.ankle_shift_label->SetInput(label.c_str());
    p.ankle_shift_label->SetVisibility(finite && !label.empty());
    // Beside the marker, toward the viewer's side of the foot (-y), where neither the shin nor the legs are.
    const Eigen::Vector3d at = displaced_m + Eigen::Vector3d(0.0, -0.07, 0.02);
    p.ankle_shift_label->GetPositionCoordinate()->SetValue(at.x(), at.y(), at.z());
}

void PlatformScene::show_ghost(const std::optional<PlatformFrame>& frame) {
    auto& p = *parts_;
    const bool shown = frame.has_value() && frame->finite;
    p.ghost_platform->SetVisibility(shown);
    p.ghost_sole->SetVisibility(shown);
    if (!shown) {
        return;
    }
    const Affine on_platform = Eigen::Translation3d(frame->pivot_m) * Eigen::Quaterniond(frame->rotation);
    place(p.ghost_platform, disc(on_platform, p.platform_radius_m * 1.02, kPlatformThickness * 1.2, 0.0));
    const double half_length = (kFootHeelX - kFootToeX) / 2;
    place(p.ghost_sole,
          on_platform * ball({kFootToeX + half_length, 0, kPlatformThickness / 2 + kFootSoleHalfThickness},
                             {half_length * 1.02, kFootHalfWidth * 1.05, kFootSoleHalfThickness * 1.1}));
}

void PlatformScene::set_envelope(const std::vector<Eigen::Vector3d>& toe_points_m) {
    auto& p = *parts_;
    vtkNew<vtkPoints> points;
    points->SetNumberOfPoints(static_cast<vtkIdType>(toe_points_m.size()));
    vtkNew<vtkCellArray> vertices;
    for (std::size_t i = 0; i < toe_points_m.size(); ++i) {
        const auto id = static_cast<vtkIdType>(i);
        points->SetPoint(id, toe_points_m[i].data());
        vertices->InsertNextCell(1, &id);
    }
    p.envelope_points->SetPoints(points);
    p.envelope_points->SetVerts(vertices);
    p.envelope_points->Modified();
}

void PlatformScene::set_envelope_visible(bool visible) {
    parts_->envelope->SetVisibility(visible);
}

void PlatformScene::apply_camera(CameraPreset preset) {
    auto& p = *parts_;
    const double height = std::max(p.mechanism.pivot_m.z(), 0.1);
    const Eigen::Vector3d focus(-0.03, 0.0, 0.7 * height);
    const double distance = 4.6 * height;
    Eigen::Vector3d from = focus;
    Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
    switch (preset) {
        case CameraPreset::kFront:  // facing the patient's toes
            from += Eigen::Vector3d(-distance, 0, 0);
            break;
        case CameraPreset::kSide:
            from += Eigen::Vector3d(0, -distance, 0);
            break;
        case CameraPreset::kTop:
            from += Eigen::Vector3d(0, 0, distance);
            up = Eigen::Vector3d::UnitX();
            break;
        case CameraPreset::kFreeOrbit:
            from += Eigen::Vector3d(-0.55, -0.70, 0.45).normalized() * distance;
            break;
    }
    vtkCamera* camera = p.renderer->GetActiveCamera();
    camera->SetFocalPoint(focus.data());
    camera->SetPosition(from.data());
    camera->SetViewUp(up.data());
    camera->SetViewAngle(30.0);
    p.renderer->ResetCameraClippingRange();
}

}  // namespace talus::ui
