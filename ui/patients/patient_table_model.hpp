#pragma once
// The clinic's patients as a table (code, name, year of birth, sport, injured side) for searching and
// choosing; filled from the store, never edited in place.
#include <vector>

#include <QAbstractTableModel>

#include "talus/sessions/patient.hpp"

namespace talus::ui {

class PatientTableModel : public QAbstractTableModel {
    Q_OBJECT
  public:
    enum Column { kCode, kName, kBirthYear, kSport, kInjuredSide, kColumnCount };
    static constexpr int kPatientIdRole = Qt::UserRole + 1;

    explicit PatientTableModel(QObject* parent = nullptr);

    void set_patients(std::vector<sessions::Patient> patients);
    /// The language changed: the headers and the injured side are worded again, the rows stay as they are.
    void retranslate();
    const sessions::Patient& patient(int row) const { return patients_.at(static_cast<std::size_t>(row)); }
    /// The row of a patient id, or -1.
    int row_of(std::int64_t patient_id) const;

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

  private:
    std::vector<sessions::Patient> patients_;
};

/// "left", "right" or "" in the console's language.
QString side_label(const std::optional<sessions::Side>& side);

}  // namespace talus::ui
