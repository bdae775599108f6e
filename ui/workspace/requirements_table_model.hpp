#pragma once
// The paper's requirements as a table (kinematics::check_requirements, the rows talus-cli requirements
// prints): what is required in clinical words, what the device measures, the bound, whether it is met
// ("unknown" when the profile cannot show it: the mass without component masses is never guessed) and how
// it was computed. The engineer's account of each row (its grid, its worst pose) is the row's tooltip.
#include <QAbstractTableModel>

#include "talus/kinematics/requirements_check.hpp"

namespace talus::ui {

class RequirementsTableModel : public QAbstractTableModel {
    Q_OBJECT
  public:
    enum Column { kRequirement, kMeasured, kBound, kMet, kHow, kColumnCount };

    explicit RequirementsTableModel(QObject* parent = nullptr);

    void set_report(kinematics::RequirementsReport report);
    const kinematics::RequirementsReport& report() const { return report_; }
    /// The language changed: every cell is worded again.
    void retranslate();

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

  private:
    QString requirement_text(const kinematics::RequirementRow& row) const;
    QString how_text(const kinematics::RequirementRow& row) const;
    static QString value_text(const std::optional<double>& value, const std::string& unit);

    kinematics::RequirementsReport report_;
};

}  // namespace talus::ui
