// The two takes a session compares. Everything in the GUI that exists once
// per take (colour, legend row, glyph actor, cursor frame) is indexed by Role.
#pragma once

#include <QObject>
#include <QString>

#include <array>
#include <memory>

namespace md {
struct Take;
namespace analysis {
struct PreparedTake;
}
}  // namespace md

namespace md::ui {
Q_NAMESPACE

enum class Role {
  Reference,  // the expert's take: what the novice is compared against
  Target,     // the novice's take
};
Q_ENUM_NS(Role)

inline constexpr std::array<Role, 2> kRoles{Role::Reference, Role::Target};

constexpr int index(Role r) { return r == Role::Reference ? 0 : 1; }

// "Reference" / "Target", for menus and messages.
QString roleTitle(Role r);
// "expert" / "novice": who a coach sees in each role.
QString roleSubject(Role r);

// Takes are immutable once loaded and shared by the document, the view and
// whatever analysis runs later on a worker thread, hence shared_ptr<const>.
using TakePtr = std::shared_ptr<const md::Take>;
// A take as loaded for the GUI: cleaned, marker set recognised (model empty
// when none fits), with its segments.
using PreparedPtr = std::shared_ptr<const md::analysis::PreparedTake>;

}  // namespace md::ui

Q_DECLARE_METATYPE(md::ui::TakePtr)
Q_DECLARE_METATYPE(md::ui::PreparedPtr)
