// The Cumberland Ankle Instability Tool scored as Hiller et al. (2006) define it: nine items, 0-30, each
// statement's own score; answers out of range refused naming the item; records per visit and ankle.
#include "talus/sessions/cait.hpp"

#include <numeric>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/store_backends.hpp"
#include "support/store_fixtures.hpp"
#include "support/temp_paths.hpp"
#include "talus/sessions/patient_progress.hpp"
#include "talus/sessions/session_store.hpp"

namespace talus::sessions {
namespace {

CaitAnswers answers(std::array<int, kCaitItemCount> positions) {
    CaitAnswers chosen;
    chosen.option_index = positions;
    return chosen;
}

class CaitOnBothBackends : public testing::StoreBackendTest {};

TEST(Cait, TheFirstStatementOfEveryItemScoresThirtyAndTheLastOfTheGradedOnesZero) {
    EXPECT_EQ(cait_score(answers({0, 0, 0, 0, 0, 0, 0, 0, 0})), kCaitMaxScore);
    // The last graded statement of each item (items 8 and 9 end with "never rolled over", which scores 3).
    EXPECT_EQ(cait_score(answers({5, 4, 3, 3, 2, 3, 4, 3, 3})), 0);
    EXPECT_EQ(cait_score(answers({5, 4, 3, 3, 2, 3, 4, 4, 4})), 6);
}

TEST(Cait, EachItemsScoresAreTheAuthorsAndSumToThirty) {
    const std::array<int, kCaitItemCount> best{5, 4, 3, 3, 2, 3, 4, 3, 3};
    int total = 0;
    for (std::size_t i = 0; i < kCaitItemCount; ++i) {
        const CaitItem& item = cait_items()[i];
        EXPECT_EQ(item.option_scores[0], best[i]) << "item " << i + 1;
        for (std::size_t option = 1; option < item.option_count; ++option) {
            const bool never_rolled_over = i >= 7 && option == item.option_count - 1;
            // Each statement scores one less than the one before, but "never rolled over" scores as the best.
            EXPECT_EQ(item.option_scores[option],
                      never_rolled_over ? best[i] : best[i] - static_cast<int>(option))
                << "item " << i + 1 << " statement " << option;
        }
        total += best[i];
    }
    EXPECT_EQ(total, 30);
    // A mixed questionnaire: 4 + 3 + 2 + 1 + 1 + 2 + 2 + 1 + 3.
    EXPECT_EQ(cait_score(answers({1, 1, 1, 2, 1, 1, 2, 2, 4})), 19);
}

TEST(Cait, APositionOutsideItsItemIsRefusedNamingTheItem) {
    const auto problem = cait_answers_problem(answers({0, 0, 0, 0, 3, 0, 0, 0, 0}));
    ASSERT_TRUE(problem);
    EXPECT_NE(problem->find("item 5 (standing on one leg) has 3 statements"), std::string::npos) << *problem;
    EXPECT_TRUE(cait_answers_problem(answers({-1, 0, 0, 0, 0, 0, 0, 0, 0})));
    EXPECT_THROW(cait_score(answers({6, 0, 0, 0, 0, 0, 0, 0, 0})), std::invalid_argument);
}

TEST(Cait, ScoresGiveTheFirstStatementWithThatScoreAndRefuseOthers) {
    const auto from = cait_answers_from_scores({4, 3, 2, 1, 1, 2, 2, 1, 3});
    ASSERT_TRUE(from);
    EXPECT_EQ(from->option_index, (std::array<int, kCaitItemCount>{1, 1, 1, 2, 1, 1, 2, 2, 0}));
    std::string problem;
    EXPECT_FALSE(cait_answers_from_scores({5, 4, 3, 3, 3, 3, 4, 3, 3}, &problem));
    EXPECT_NE(problem.find("item 5 (standing on one leg) scores 0 to 2; got 3"), std::string::npos)
        << problem;
}

TEST_P(CaitOnBothBackends, RecordsKeepTheVisitTheAnkleTheAnswersAndTheScore) {
    auto [store, patient, run] = testing::store_with_run(fresh_location("cait.sqlite"));
    NewCaitRecord first;
    first.side = Side::kLeft;
    first.answers = answers({1, 1, 1, 2, 1, 1, 2, 2, 4});
    first.assessed_at = "2026-12-01T10:00:00Z";
    first.notes = "first visit";
    store.add_cait(patient.id, first);
    NewCaitRecord later = first;
    later.answers = answers({0, 0, 0, 0, 0, 0, 0, 0, 0});
    later.assessed_at = "2026-12-15T10:00:00Z";
    store.add_cait(patient.id, later);
    NewCaitRecord wrong = first;
    wrong.answers = answers({0, 0, 0, 0, 0, 0, 0, 0, 9});
    EXPECT_THROW(store.add_cait(patient.id, wrong), StoreError);

    const auto records = store.cait_records(patient.id);
    ASSERT_EQ(records.size(), 2u);
    EXPECT_EQ(records[0].side, Side::kLeft);
    EXPECT_EQ(records[0].score, 19);
    EXPECT_EQ(records[0].assessed_at, "2026-12-01T10:00:00Z");
    EXPECT_EQ(records[0].notes, "first visit");
    EXPECT_EQ(records[1].score, 30);

    const auto json = nlohmann::json::parse(patient_progress_to_json(patient_progress(store, patient.id)));
    ASSERT_EQ(json["cait"].size(), 2u);
    EXPECT_EQ(json["cait"][0]["date"], "2026-12-01T10:00:00Z");
    EXPECT_EQ(json["cait"][0]["side"], "left");
    EXPECT_EQ(json["cait"][0]["score"], 19);
    EXPECT_EQ(json["cait"][0]["answers"], nlohmann::json({4, 3, 2, 1, 1, 2, 2, 1, 3}));
}

TALUS_ON_BOTH_BACKENDS(CaitOnBothBackends);

}  // namespace
}  // namespace talus::sessions
