#include "charts/violin_chart.hpp"

#include <algorithm>

#include <QAreaSeries>
#include <QCategoryAxis>
#include <QEvent>
#include <QLegendMarker>
#include <QLineSeries>
#include <QValueAxis>

#include "common/clinical_labels.hpp"

namespace talus::ui {

namespace {

constexpr double kHalfWidth = 0.4;  // of a violin at its widest, in category units

/// A violin is a density estimate: the histogram smoothed by a [1 2 1] kernel, so that one bin holding one
/// grid value fewer than its neighbours does not show as a notch.
std::vector<double> smoothed(const std::vector<double>& density) {
    std::vector<double> out(density.size());
    for (std::size_t i = 0; i < density.size(); ++i) {
        const double before = i > 0 ? density[i - 1] : density[i];
        const double after = i + 1 < density.size() ? density[i + 1] : density[i];
        out[i] = 0.25 * before + 0.5 * density[i] + 0.25 * after;
    }
    return out;
}

void hide_from_legend(QChart* chart, QAbstractSeries* series) {
    for (QLegendMarker* marker : chart->legend()->markers(series)) {
        marker->setVisible(false);
    }
}

QLineSeries* outline(const QList<QPointF>& points, const QPen& pen, QObject* parent) {
    auto* series = new QLineSeries(parent);
    series->append(points);
    series->setPen(pen);
    return series;
}

}  // namespace

ViolinChart::ViolinChart(QWidget* parent) : QChartView(parent) {
    setRenderHint(QPainter::Antialiasing);
    chart()->legend()->setAlignment(Qt::AlignBottom);
    setMinimumSize(480, 360);
    retranslate();
}

void ViolinChart::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QChartView::changeEvent(event);
}

void ViolinChart::retranslate() {
    chart()->setTitle(tr("Reachable orientations per movement"));
    // The series, the axis title and the movements under the violins are named as they are drawn.
    if (shown_) {
        draw();
    }
}

void ViolinChart::show_distributions(const std::array<kinematics::AxisDistribution, 3>& axes,
                                     const kinematics::RangeOfMotion& clinical_range) {
    shown_ = Shown{axes, clinical_range};
    draw();
}

void ViolinChart::draw() {
    const std::array<kinematics::AxisDistribution, 3>& axes = shown_->axes;
    const kinematics::RangeOfMotion& clinical_range = shown_->clinical_range;
    QChart* c = chart();
    c->removeAllSeries();
    for (QAbstractAxis* axis : c->axes()) {
        c->removeAxis(axis);
        delete axis;
    }
    auto* x_axis = new QCategoryAxis;
    auto* y_axis = new QValueAxis;
    x_axis->setRange(-0.5, 2.5);
    x_axis->setLabelsPosition(QCategoryAxis::AxisLabelsPositionOnValue);
    y_axis->setTitleText(tr("Angle (degrees)"));
    c->addAxis(x_axis, Qt::AlignBottom);
    c->addAxis(y_axis, Qt::AlignLeft);

    double lowest = 0.0;
    double highest = 0.0;
    // Left to right as the clinic lists them: dorsiflexion, eversion, abduction.
    const std::array<int, 3> order{kinematics::kTheta, kinematics::kPhi, kinematics::kPsi};
    for (std::size_t slot = 0; slot < order.size(); ++slot) {
        const int axis = order[slot];
        const auto& d = axes[static_cast<std::size_t>(axis)];
        const auto& range = clinical_range.axis(axis);
        const auto centre = static_cast<double>(slot);
        x_axis->append(movement_name(static_cast<kinematics::Axis>(axis)), centre);
        lowest = std::min({lowest, d.min, range.min_deg});
        highest = std::max({highest, d.max, range.max_deg});

        // The violin: each bin's density as a half-width either side of the centre line.
        auto* right = new QLineSeries(c);
        auto* left = new QLineSeries(c);
        const std::vector<double> density = smoothed(d.density);
        const double peak = density.empty() ? 1.0 : *std::max_element(density.begin(), density.end());
        const double bin = density.empty() ? 0.0 : (d.histogram_hi - d.histogram_lo) / density.size();
        right->append(centre, d.histogram_lo);
        left->append(centre, d.histogram_lo);
        for (std::size_t i = 0; i < density.size(); ++i) {
            const double width = peak > 0.0 ? kHalfWidth * density[i] / peak : 0.0;
            const double at = d.histogram_lo + bin * (static_cast<double>(i) + 0.5);
            right->append(centre + width, at);
            left->append(centre - width, at);
        }
        right->append(centre, d.histogram_hi);
        left->append(centre, d.histogram_hi);
        violin_points_[static_cast<std::size_t>(axis)] = static_cast<int>(right->count() + left->count());
        auto* violin = new QAreaSeries(right, left);
        violin->setName(tr("Reachable workspace"));
        violin->setColor(QColor(90, 140, 210, 150));
        violin->setBorderColor(QColor(40, 80, 150));
        c->addSeries(violin);

        // The clinical range as a box, and the median with the quartiles as a bar.
        const double box = kHalfWidth + 0.05;
        auto* clinical = outline({{centre - box, range.min_deg},
                                  {centre + box, range.min_deg},
                                  {centre + box, range.max_deg},
                                  {centre - box, range.max_deg},
                                  {centre - box, range.min_deg}},
                                 QPen(QColor(200, 60, 30), 2, Qt::DashLine), c);
        clinical->setName(tr("Clinical range"));
        c->addSeries(clinical);
        auto* quartiles = outline({{centre, d.quantiles[1]}, {centre, d.quantiles[3]}},
                                  QPen(QColor(30, 30, 30), 6, Qt::SolidLine, Qt::FlatCap), c);
        quartiles->setName(tr("Quartiles"));
        c->addSeries(quartiles);
        auto* median = outline({{centre - 0.08, d.quantiles[2]}, {centre + 0.08, d.quantiles[2]}},
                               QPen(Qt::white, 3), c);
        median->setName(tr("Median"));
        c->addSeries(median);
        for (QAbstractSeries* series :
             std::initializer_list<QAbstractSeries*>{violin, clinical, quartiles, median}) {
            series->attachAxis(x_axis);
            series->attachAxis(y_axis);
            if (slot > 0) {
                hide_from_legend(c, series);
            }
        }
    }
    y_axis->setRange(lowest - 5.0, highest + 5.0);
    y_axis->applyNiceNumbers();
}

}  // namespace talus::ui
