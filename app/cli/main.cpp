// talus-cli: the kinematics core, plans, the store and the device from a shell, JSON on stdout.
#include <algorithm>
#include <array>
#include <exception>
#include <iostream>

#include <QCoreApplication>

#include "argument_list.hpp"
#include "commands.hpp"

namespace {

using talus::cli::Command;

constexpr std::array kCommands{
    Command{"ik", "ik --pose x,y,z,psi,theta,phi [--method geometric|screw] | ik --csv FILE",
            talus::cli::run_ik},
    Command{"fk", "fk --lengths l1,l2,l3", talus::cli::run_fk},
    Command{"workspace", "workspace --kind orientation|position [--samples N] [--csv OUT]",
            talus::cli::run_workspace},
    Command{"singularities", "singularities [--condition-bound K]", talus::cli::run_singularities},
    Command{"rom", "rom [--step DEG] [--side left|right]", talus::cli::run_rom},
    Command{"statics", "statics --pose psi,theta,phi --force fx,fy,fz --point x,y,z",
            talus::cli::run_statics},
    Command{"requirements", "requirements [--step DEG] [--format json|text]", talus::cli::run_requirements},
    Command{"validate",
            "validate PLAN [--side left|right] [--patient-rom psi_lo,psi_hi,theta_lo,theta_hi,phi_lo,phi_hi] "
            "[--condition-bound K]",
            talus::cli::run_validate},
    Command{"expand", "expand PLAN [--side left|right] [--rate HZ] [--db FILE|URI]", talus::cli::run_expand},
    Command{
        "patients",
        "patients add --code CODE [--name N] [--birth-year Y] [--sport S] [--side left|right] "
        "[--ankle-axis-height-cm CM]"
        " | patients list | patients rename --code CODE --to NEW"
        " | patients edit --code CODE --ankle-axis-height-cm CM|profile | patients assess --code CODE --rom "
        "psi_lo,psi_hi,theta_lo,theta_hi,phi_lo,phi_hi"
        " | patients pain --code CODE --run ID [--before 0-10] [--after 0-10]"
        " | patients pain-rule --code CODE --stop-at 1-10|none"
        " | patients cait --code CODE --side left|right --answers s1,...,s9 (each item's score) [--notes T]"
        " | patients progress --code CODE  [--db FILE|URI]",
        talus::cli::run_patients},
    Command{"runs", "runs list [--patient CODE] [--db FILE|URI]", talus::cli::run_runs},
    Command{"replay", "replay --run ID [--csv OUT] [--db FILE|URI]", talus::cli::run_replay},
    Command{
        "db",
        "db check [--db FILE] | db recover RECOVERY-FILE|--all [--db FILE|URI] | db waiting [--db FILE|URI]"
        " | db copy --from FILE --to URI [--user ADMIN]",
        talus::cli::run_db},
    Command{"users",
            "users add --name N --role therapist|admin | users list | users passwd --name N | users role "
            "--name N "
            "--role therapist|admin | users disable|enable --name N  [--db FILE|URI]",
            talus::cli::run_users},
    Command{"audit",
            "audit list [--patient CODE] [--user NAME] | audit verify [--anchor ID:HASH] | audit head  [--as "
            "ADMIN] "
            "[--db FILE|URI]",
            talus::cli::run_audit},
    Command{"run",
            "run PLAN --patient ID [--side left|right] --strapped --limits-confirmed --pain-before 0-10 "
            "[--device sim|serial:PATH] [--db FILE|URI] [--user NAME] [--time-scale K] [--speed PERCENT]",
            talus::cli::run_run},
};

void print_usage(std::ostream& stream) {
    stream << "usage: talus-cli COMMAND [options]   (every command takes --profile FILE)\n";
    for (const Command& command : kCommands) {
        stream << "  " << command.usage << "\n";
    }
    stream << "Once a database has users, commands that read or change patient data take --user NAME (the\n"
              "password from TALUS_PASSWORD, or asked without echo on a terminal).\n";
}

}  // namespace

int main(int argc, char** argv) {
    std::ios::sync_with_stdio(false);
    // QStandardPaths names the user's data directory after the application (--db overrides it).
    QCoreApplication::setApplicationName("talus");
    if (argc < 2 || std::string_view(argv[1]) == "--help" || std::string_view(argv[1]) == "help") {
        print_usage(argc < 2 ? std::cerr : std::cout);
        return argc < 2 ? talus::cli::kBadInput : talus::cli::kAnswered;
    }
    const std::string_view name = argv[1];
    const std::vector<std::string> words(argv + 2, argv + argc);
    talus::cli::CommandContext context{std::cout, std::cerr};
    for (const Command& command : kCommands) {
        if (command.name != name) {
            continue;
        }
        // COMMAND --help: that command's usage on stdout, and nothing run.
        if (std::find(words.begin(), words.end(), "--help") != words.end()) {
            context.out << "usage: talus-cli " << command.usage << "   [--profile FILE]\n";
            return talus::cli::kAnswered;
        }
        try {
            return command.run(words, context);
        } catch (const talus::cli::UsageError& error) {
            std::cerr << "talus-cli " << name << ": " << error.what() << "\nusage: talus-cli "
                      << command.usage << "\n";
        } catch (const std::exception& error) {
            // Domain errors (a malformed profile or plan, a database that cannot be opened) name what is
            // wrong.
            std::cerr << "talus-cli " << name << ": " << error.what() << "\n";
        }
        return talus::cli::kBadInput;
    }
    std::cerr << "talus-cli: unknown command '" << name << "'\n";
    print_usage(std::cerr);
    return talus::cli::kBadInput;
}
