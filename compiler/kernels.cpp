#include "compiler/kernels.hpp"

namespace beltc::eq {

const char* spelling(Type type) {
  switch (type) {
#define BELTC_EQ_SPELLING(id, storage, text) \
  case Type::id:                             \
    return text;
    BELTC_EQ_TYPES(BELTC_EQ_SPELLING)
#undef BELTC_EQ_SPELLING
  }
  return "?";
}

bool isList(Type type) {
  return type == Type::RealList || type == Type::HarmonicList || type == Type::PulleyDiscList ||
         type == Type::SourcePositionList || type == Type::SlipLinkList;
}

const std::vector<std::string>& enumerators(Type type) {
  static const std::vector<std::string> none;
  static const std::vector<std::string> span = {"rt::SpanMode::Taut", "rt::SpanMode::Slack"};
  static const std::vector<std::string> arm = {"rt::ArmMode::Stuck", "rt::ArmMode::SlidingIn",
                                               "rt::ArmMode::SlidingOut"};
  static const std::vector<std::string> stop = {"rt::StopMode::Free", "rt::StopMode::AtMin",
                                                "rt::StopMode::AtMax"};
  static const std::vector<std::string> valve = {"rt::ValveMode::Open", "rt::ValveMode::Closed"};
  static const std::vector<std::string> clutch = {"rt::ClutchMode::Free", "rt::ClutchMode::Engaged",
                                                  "rt::ClutchMode::Held"};
  static const std::vector<std::string> coupling = {"rt::CouplingMode::Stuck",
                                                    "rt::CouplingMode::SlidingForward",
                                                    "rt::CouplingMode::SlidingBack"};
  static const std::vector<std::string> slip = {"rt::SlipMode::Stuck", "rt::SlipMode::Forward",
                                                "rt::SlipMode::Back"};
  static const std::vector<std::string> load = {"rt::LoadKind::None", "rt::LoadKind::Constant",
                                                "rt::LoadKind::OverTime", "rt::LoadKind::OverAngle",
                                                "rt::LoadKind::OverSpeed"};
  switch (type) {
    case Type::SpanMode:
      return span;
    case Type::ArmMode:
      return arm;
    case Type::StopMode:
      return stop;
    case Type::ValveMode:
      return valve;
    case Type::ClutchMode:
      return clutch;
    case Type::CouplingMode:
      return coupling;
    case Type::SlipMode:
      return slip;
    case Type::LoadKind:
      return load;
    default:
      return none;
  }
}

}  // namespace beltc::eq
