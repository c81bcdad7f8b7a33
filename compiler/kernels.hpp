// The value types and the kernels of the equation IR (equations.hpp), each
// declared once: a type by its runtime C++ type, a kernel by the runtime
// function it calls and how the C++ printer writes it. The kernel's result
// and operand types are read off the function, so that the table cannot
// disagree with the runtime. The interpreter instantiates an evaluator per
// kernel from the same list (interpreter/evaluator.cpp).
//
// Kernels are physics-free glue where they are not runtime functions: the
// arithmetic, field access and aggregate construction below (namespace ops),
// each a one-liner the printer writes as C++ operators and braces.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "beltc/runtime/coupling.hpp"
#include "beltc/runtime/excitation.hpp"
#include "beltc/runtime/geometry.hpp"
#include "beltc/runtime/loads.hpp"
#include "beltc/runtime/slip.hpp"
#include "beltc/runtime/sources.hpp"
#include "beltc/runtime/span.hpp"
#include "beltc/runtime/tables.hpp"
#include "beltc/runtime/tensioner.hpp"

namespace beltc::eq {

// X(id, storage type, C++ spelling in the generated code)
#define BELTC_EQ_TYPES(X)                                                         \
  X(Real, double, "double")                                                       \
  X(Integer, int, "int")                                                          \
  X(Flag, bool, "bool")                                                           \
  X(Text, std::string, "std::string")                                             \
  X(Point, rt::Point, "rt::Point")                                                \
  X(Direction, rt::Direction, "rt::Direction")                                    \
  X(ArmPosition, rt::ArmPosition, "rt::ArmPosition")                              \
  X(StretchPartials, rt::SpanStretchPartials, "rt::SpanStretchPartials")          \
  X(CrankMotion, rt::CrankMotion, "rt::CrankMotion")                              \
  X(StrutGeometry, rt::StrutGeometry, "rt::StrutGeometry")                        \
  X(SpanParameters, rt::SpanParameters, "rt::SpanParameters")                     \
  X(SpanReference, rt::SpanReference, "rt::SpanReference")                        \
  X(Friction, rt::Friction, "rt::Friction")                                       \
  X(StopParameters, rt::StopParameters, "rt::StopParameters")                     \
  X(StrutParameters, rt::StrutParameters, "rt::StrutParameters")                  \
  X(LoadKind, rt::LoadKind, "rt::LoadKind")                                       \
  X(LoadTorque, rt::LoadTorque, "rt::LoadTorque")                                 \
  X(Harmonic, rt::HarmonicCoefficients, "rt::HarmonicCoefficients")               \
  X(HarmonicList, std::vector<rt::HarmonicCoefficients>, "rt::HarmonicCoefficients") \
  X(RealList, std::vector<double>, "double")                                      \
  X(Spline, rt::PeriodicSpline, "rt::PeriodicSpline")                             \
  X(PulleyDisc, rt::PulleyDisc, "rt::PulleyDisc")                                 \
  X(PulleyDiscList, std::vector<rt::PulleyDisc>, "rt::PulleyDisc")                \
  X(SpanMode, rt::SpanMode, "rt::SpanMode")                                       \
  X(ArmMode, rt::ArmMode, "rt::ArmMode")                                          \
  X(StopMode, rt::StopMode, "rt::StopMode")                                       \
  X(ValveMode, rt::ValveMode, "rt::ValveMode")                                    \
  X(ClutchMode, rt::ClutchMode, "rt::ClutchMode")                                 \
  X(CouplingMode, rt::CouplingMode, "rt::CouplingMode")                           \
  X(SlipMode, rt::SlipMode, "rt::SlipMode")                                       \
  X(SlipLink, rt::SlipLink, "rt::SlipLink")                                       \
  X(SlipLinkList, std::vector<rt::SlipLink>, "rt::SlipLink")                      \
  X(SpringCoupling, rt::SpringCoupling, "rt::SpringCoupling")                     \
  X(ClutchParameters, rt::ClutchParameters, "rt::ClutchParameters")               \
  X(SourcePosition, rt::SourcePosition, "rt::SourcePosition")                     \
  X(SourcePositionList, std::vector<rt::SourcePosition>, "rt::SourcePosition")    \
  X(SourceTable, rt::SourceTable, "rt::SourceTable")

enum class Type : std::uint8_t {
#define BELTC_EQ_TYPE_ID(id, storage, spelling) id,
  BELTC_EQ_TYPES(BELTC_EQ_TYPE_ID)
#undef BELTC_EQ_TYPE_ID
};

// The C++ spelling of a type; a list is std::array<element, N> in the
// generated code (the element's spelling).
const char* spelling(Type type);
bool isList(Type type);
// The enumerators of a mode or kind type, as the generated code names them
// ("rt::SpanMode::Taut"), by value; empty for other types.
const std::vector<std::string>& enumerators(Type type);

namespace detail {
template <class T>
struct TypeOf;
#define BELTC_EQ_TYPE_OF(id, storage, spelling) \
  template <>                                   \
  struct TypeOf<storage> {                      \
    static constexpr Type value = Type::id;     \
  };
BELTC_EQ_TYPES(BELTC_EQ_TYPE_OF)
#undef BELTC_EQ_TYPE_OF
// What the runtime's functions take for the stored types.
template <>
struct TypeOf<std::string_view> {
  static constexpr Type value = Type::Text;
};
template <>
struct TypeOf<std::span<const double>> {
  static constexpr Type value = Type::RealList;
};
template <>
struct TypeOf<std::span<const rt::HarmonicCoefficients>> {
  static constexpr Type value = Type::HarmonicList;
};
template <>
struct TypeOf<std::span<const rt::PulleyDisc>> {
  static constexpr Type value = Type::PulleyDiscList;
};
template <>
struct TypeOf<std::span<const rt::SlipLink>> {
  static constexpr Type value = Type::SlipLinkList;
};
template <>
struct TypeOf<std::span<const rt::SourcePosition>> {
  static constexpr Type value = Type::SourcePositionList;
};
}  // namespace detail

template <class T>
constexpr Type typeOf = detail::TypeOf<std::remove_cvref_t<T>>::value;

// The glue kernels.
namespace ops {
constexpr double add(double a, double b) { return a + b; }
constexpr double subtract(double a, double b) { return a - b; }
constexpr double multiply(double a, double b) { return a * b; }
constexpr double divide(double a, double b) { return a / b; }
constexpr int addIntegers(int a, int b) { return a + b; }
inline std::string concatenate(std::string_view a, std::string_view b) {
  return std::string(a) + std::string(b);
}

constexpr double crankAngle(const rt::CrankMotion& m) { return m.angle; }
constexpr double crankRate(const rt::CrankMotion& m) { return m.rate; }
constexpr rt::CrankMotion frozenCrank(double angle) { return {angle, 0.0}; }
// (On the state's scalar type T, as the kernels they feed: kKernelsOn.)
template <class T>
constexpr T pointX(rt::BasicPoint<T> p) { return p.x; }
template <class T>
constexpr T pointY(rt::BasicPoint<T> p) { return p.y; }
template <class T>
constexpr rt::BasicPoint<T> point(T x, T y) { return {x, y}; }
template <class T>
constexpr rt::BasicDirection<T> direction(T cos, T sin) { return {cos, sin}; }
template <class T>
constexpr rt::BasicPoint<T> positionCenter(const rt::BasicArmPosition<T>& p) { return p.center; }
template <class T>
constexpr rt::BasicPoint<T> positionPerAngle(const rt::BasicArmPosition<T>& p) { return p.perAngle; }
template <class T>
constexpr T partialsStretch(const rt::BasicSpanStretchPartials<T>& p) { return p.stretch; }
template <class T>
constexpr T partialsByLeaving(const rt::BasicSpanStretchPartials<T>& p) { return p.byLeaving; }
template <class T>
constexpr T partialsByArriving(const rt::BasicSpanStretchPartials<T>& p) { return p.byArriving; }
template <class T>
constexpr rt::BasicPoint<T> partialsByLeavingCenter(const rt::BasicSpanStretchPartials<T>& p) {
  return p.byLeavingCenter;
}
template <class T>
constexpr rt::BasicPoint<T> partialsByArrivingCenter(const rt::BasicSpanStretchPartials<T>& p) {
  return p.byArrivingCenter;
}
template <class T>
constexpr rt::BasicPoint<T> partialsUnit(const rt::BasicSpanStretchPartials<T>& p) { return p.unit; }
template <class T>
constexpr T partialsLength(const rt::BasicSpanStretchPartials<T>& p) { return p.length; }
template <class T>
constexpr T strutLength(const rt::BasicStrutGeometry<T>& s) { return s.length; }
template <class T>
constexpr T strutLengthPerAngle(const rt::BasicStrutGeometry<T>& s) { return s.lengthPerAngle; }
constexpr double spanLength(const rt::SpanParameters& p) { return p.length; }
constexpr double spanDampingPerLength(const rt::SpanParameters& p) { return p.dampingPerLength; }
inline double loadMean(const rt::LoadTorque& l) { return l.mean(); }
template <class T>
T loadAt(const rt::LoadTorque& l, double t, T angle) {
  return l.at(t, angle);
}
template <class T>
T loadAtSpeed(const rt::LoadTorque& l, T speed) {
  return l.atSpeed(speed);
}

constexpr rt::SpanReference spanReference(double length, double direction, rt::Point unit) {
  return {length, direction, unit};
}
constexpr rt::Friction friction(double loading, double unloading) { return {loading, unloading}; }
constexpr rt::StopParameters stops(double min, double max, double stiffness, double damping) {
  return {min, max, stiffness, damping};
}
constexpr rt::SpringCoupling springCoupling(double preload, double rate, double damping,
                                            double friction) {
  return {preload, rate, damping, friction};
}
constexpr rt::ClutchParameters clutch(double stiffness, double exponent, double dragViscous,
                                      double dragCoulomb) {
  return {stiffness, exponent, dragViscous, dragCoulomb};
}
constexpr rt::StrutParameters strut(double preload, double rate, double nominalLength,
                                    double oilStiffness, double oilDamping) {
  return {preload, rate, nominalLength, oilStiffness, oilDamping};
}
constexpr rt::LoadTorque loadTorque(rt::LoadKind kind, double constant, std::span<const double> keys,
                                    std::span<const double> values) {
  return {kind, constant, keys, values};
}
inline rt::PeriodicSpline periodicSpline(std::span<const double> knots,
                                         std::span<const double> values, double period) {
  return rt::PeriodicSpline(knots, values, period);
}
constexpr rt::PulleyDisc pulleyDisc(std::string_view name, rt::Point center, double radius) {
  return {name, center, radius};
}
template <class T>
constexpr rt::BasicSlipLink<T> slipLink(rt::SlipMode mode, T capstan, T tension,
                                        rt::SpanMode span, double dampingPerLength) {
  return {mode, capstan, tension, span, dampingPerLength};
}
constexpr rt::SourcePosition sourcePosition(std::string_view element, int lineDelta, int column) {
  return {element, lineDelta, column};
}
constexpr rt::SourceTable sourceTable(std::string_view file,
                                      std::span<const rt::SourcePosition> positions) {
  return {file, positions};
}
// The runtime's overloads, by the form the equations use.
template <class T>
rt::BasicArmPosition<T> armPosition(rt::Point pivot, double length, rt::BasicDirection<T> a) {
  return rt::armPosition(pivot, length, a);
}
template <class T>
rt::BasicStrutGeometry<T> strutGeometry(rt::Point pivot, double attachment,
                                        rt::BasicDirection<T> arm, rt::Point anchor) {
  return rt::strutGeometry(pivot, attachment, arm, anchor);
}
inline std::string clearanceMessage(std::string_view tensioner, std::string_view span,
                                    std::string_view pulley, double angle, double t) {
  return rt::clearanceMessage(tensioner, span, pulley, angle, t);
}
inline std::string clearanceMessageOfTwo(std::string_view tensioner, std::string_view span,
                                         std::string_view pulley, double angle, double t,
                                         std::string_view other) {
  return rt::clearanceMessage(tensioner, span, pulley, angle, t, other);
}
inline std::string armInfeasibility(std::string_view tensioner, const rt::StopParameters& stops,
                                    double angle, const rt::PulleyDisc& own,
                                    std::span<const rt::PulleyDisc> others) {
  return rt::armInfeasibility(tensioner, stops, angle, own, others);
}
inline std::string armInfeasibilityWithoutStops(std::string_view tensioner, double angle,
                                                const rt::PulleyDisc& own,
                                                std::span<const rt::PulleyDisc> others) {
  return rt::armInfeasibility(tensioner, angle, own, others);
}
}  // namespace ops

// How the C++ printer writes a call.
enum class Form : std::uint8_t {
  Call,       // text(a, b, ...)
  Member,     // a.text
  Method,     // a.text(b, ...)
  Infix,      // a text b
  Aggregate,  // text{a, b, ...}
};

// X(id, function, form, text). A kernel on the state's scalar type names
// its instantiation <T>: the table is instantiated with T = double for the
// generated code and the interpreter, and with T = rt::Dual for the
// linearisation (interpreter/evaluator.hpp), from this one list.
#define BELTC_EQ_KERNELS(X)                                                            \
  X(Add, ops::add, Infix, "+")                                                          \
  X(Subtract, ops::subtract, Infix, "-")                                                \
  X(Multiply, ops::multiply, Infix, "*")                                                \
  X(Divide, ops::divide, Infix, "/")                                                    \
  X(AddIntegers, ops::addIntegers, Infix, "+")                                          \
  X(Concatenate, ops::concatenate, Call, "std::string")                                 \
  X(CrankAngle, ops::crankAngle, Member, "angle")                                       \
  X(CrankRate, ops::crankRate, Member, "rate")                                          \
  X(FrozenCrank, ops::frozenCrank, Aggregate, "rt::CrankMotion")                        \
  X(PointX, ops::pointX<T>, Member, "x")                                                \
  X(PointY, ops::pointY<T>, Member, "y")                                                \
  X(MakePoint, ops::point<T>, Aggregate, "rt::Point")                                   \
  X(MakeDirection, ops::direction<T>, Aggregate, "rt::Direction")                       \
  X(PositionCenter, ops::positionCenter<T>, Member, "center")                           \
  X(PositionPerAngle, ops::positionPerAngle<T>, Member, "perAngle")                     \
  X(PartialsStretch, ops::partialsStretch<T>, Member, "stretch")                        \
  X(PartialsByLeaving, ops::partialsByLeaving<T>, Member, "byLeaving")                  \
  X(PartialsByArriving, ops::partialsByArriving<T>, Member, "byArriving")               \
  X(PartialsByLeavingCenter, ops::partialsByLeavingCenter<T>, Member, "byLeavingCenter") \
  X(PartialsByArrivingCenter, ops::partialsByArrivingCenter<T>, Member, "byArrivingCenter") \
  X(PartialsUnit, ops::partialsUnit<T>, Member, "unit")                                 \
  X(PartialsLength, ops::partialsLength<T>, Member, "length")                           \
  X(StrutLength, ops::strutLength<T>, Member, "length")                                 \
  X(StrutLengthPerAngle, ops::strutLengthPerAngle<T>, Member, "lengthPerAngle")         \
  X(SpanLength, ops::spanLength, Member, "length")                                      \
  X(SpanDampingPerLength, ops::spanDampingPerLength, Member, "dampingPerLength")        \
  X(LoadMean, ops::loadMean, Method, "mean")                                            \
  X(LoadAt, ops::loadAt<T>, Method, "at")                                               \
  X(LoadAtSpeed, ops::loadAtSpeed<T>, Method, "atSpeed")                                \
  X(MakeSpanReference, ops::spanReference, Aggregate, "rt::SpanReference")              \
  X(MakeFriction, ops::friction, Aggregate, "rt::Friction")                             \
  X(MakeStops, ops::stops, Aggregate, "rt::StopParameters")                             \
  X(MakeStrut, ops::strut, Aggregate, "rt::StrutParameters")                            \
  X(MakeLoadTorque, ops::loadTorque, Aggregate, "rt::LoadTorque")                       \
  X(MakeSpline, ops::periodicSpline, Call, "rt::PeriodicSpline")                        \
  X(MakePulleyDisc, ops::pulleyDisc, Aggregate, "rt::PulleyDisc")                       \
  X(MakeSourcePosition, ops::sourcePosition, Aggregate, "rt::SourcePosition")           \
  X(MakeSourceTable, ops::sourceTable, Aggregate, "rt::SourceTable")                    \
  X(Located, rt::located, Call, "rt::located")                                          \
  X(SpanParametersOf, rt::spanParameters, Call, "rt::spanParameters")                   \
  X(Harmonic, rt::harmonic, Call, "rt::harmonic")                                       \
  X(InterpolateClamped, rt::interpolateClamped<T>, Call, "rt::interpolateClamped")      \
  X(OrderExcitation, rt::orderExcitation, Call, "rt::orderExcitation")                  \
  X(SeriesExcitation, rt::seriesExcitation, Call, "rt::seriesExcitation")               \
  X(OrderAcceleration, rt::orderAcceleration, Call, "rt::orderAcceleration")            \
  X(SeriesAcceleration, rt::seriesAcceleration, Call, "rt::seriesAcceleration")         \
  X(SpanStretchPartials, rt::spanStretchPartials<T>, Call, "rt::spanStretchPartials")   \
  X(SpanTension, rt::spanTension<T>, Call, "rt::spanTension")                           \
  X(SpanForce, rt::spanForce<T>, Call, "rt::spanForce")                                 \
  X(SpanGuard, rt::spanGuard, Call, "rt::spanGuard")                                    \
  X(SpanGuardName, rt::spanGuardName, Call, "rt::spanGuardName")                        \
  X(OtherSpanMode, rt::otherSpanMode, Call, "rt::otherSpanMode")                        \
  X(SpanModeOf, rt::spanModeOf, Call, "rt::spanModeOf")                                 \
  X(SpanStrainEnergy, rt::spanStrainEnergy, Call, "rt::spanStrainEnergy")               \
  X(SpanDissipation, rt::spanDissipation, Call, "rt::spanDissipation")                  \
  X(BeltTorque, rt::beltTorque<T>, Call, "rt::beltTorque")                              \
  X(CoordinateAcceleration, rt::coordinateAcceleration<T>, Call, "rt::coordinateAcceleration") \
  X(HubLoad, rt::hubLoad, Call, "rt::hubLoad")                                          \
  X(HubLoadDirection, rt::hubLoadDirection, Call, "rt::hubLoadDirection")               \
  X(HubShare, rt::hubShare<T>, Call, "rt::hubShare")                                    \
  X(SlipMargin, rt::slipMargin, Call, "rt::slipMargin")                                 \
  X(CurrentWrap, rt::currentWrap<T>, Call, "rt::currentWrap")                           \
  X(CentrifugalEnergy, rt::centrifugalEnergy, Call, "rt::centrifugalEnergy")            \
  X(Rotated, rt::rotated<T>, Call, "rt::rotated")                                       \
  X(ArmPositionOf, ops::armPosition<T>, Call, "rt::armPosition")                        \
  X(ArmBeltTorque, rt::armBeltTorque<T>, Call, "rt::armBeltTorque")                     \
  X(StopTorque, rt::stopTorque<T>, Call, "rt::stopTorque")                              \
  X(SpringTorque, rt::springTorque<T>, Call, "rt::springTorque")                        \
  X(StrutGeometryOf, ops::strutGeometry<T>, Call, "rt::strutGeometry")                  \
  X(StrutSpringForce, rt::strutSpringForce<T>, Call, "rt::strutSpringForce")            \
  X(StrutTorque, rt::strutTorque<T>, Call, "rt::strutTorque")                           \
  X(ArmOtherTorque, rt::armOtherTorque<T>, Call, "rt::armOtherTorque")                  \
  X(FrictionTorque, rt::frictionTorque<T>, Call, "rt::frictionTorque")                  \
  X(FrictionArmAcceleration, rt::frictionArmAcceleration<T>, Call, "rt::frictionArmAcceleration") \
  X(HydraulicForceRate, rt::hydraulicForceRate<T>, Call, "rt::hydraulicForceRate")      \
  X(FrictionGuard, rt::frictionGuard, Call, "rt::frictionGuard")                        \
  X(FrictionGuardName, rt::frictionGuardName, Call, "rt::frictionGuardName")            \
  X(StopGuard, rt::stopGuard, Call, "rt::stopGuard")                                    \
  X(StopGuardName, rt::stopGuardName, Call, "rt::stopGuardName")                        \
  X(ValveGuard, rt::valveGuard, Call, "rt::valveGuard")                                 \
  X(ValveGuardName, rt::valveGuardName, Call, "rt::valveGuardName")                     \
  X(ContactGuard, rt::contactGuard, Call, "rt::contactGuard")                           \
  X(ContactGuardName, rt::contactGuardName, Call, "rt::contactGuardName")               \
  X(ClearanceGuard, rt::clearanceGuard, Call, "rt::clearanceGuard")                     \
  X(ClearanceGuardName, rt::clearanceGuardName, Call, "rt::clearanceGuardName")         \
  X(ContactMessage, rt::contactMessage, Call, "rt::contactMessage")                     \
  X(ClearanceMessage, ops::clearanceMessage, Call, "rt::clearanceMessage")              \
  X(ClearanceMessageOfTwo, ops::clearanceMessageOfTwo, Call, "rt::clearanceMessage")    \
  X(SwitchStop, rt::switchStop, Call, "rt::switchStop")                                 \
  X(SwitchValve, rt::switchValve, Call, "rt::switchValve")                              \
  X(DamperAfterSwitch, rt::damperForceAfterSwitch, Call, "rt::damperForceAfterSwitch")  \
  X(FrictionModeAfterSwitch, rt::frictionModeAfterSwitch, Call, "rt::frictionModeAfterSwitch") \
  X(FrictionRateAfterSwitch, rt::frictionRateAfterSwitch, Call, "rt::frictionRateAfterSwitch") \
  X(ArmModeAtRest, rt::armModeAtRest, Call, "rt::armModeAtRest")                        \
  X(StopModeOf, rt::stopModeOf, Call, "rt::stopModeOf")                                 \
  X(ValveModeOf, rt::valveModeOf, Call, "rt::valveModeOf")                              \
  X(ModeOfRate, rt::modeOfRate, Call, "rt::modeOfRate")                                 \
  X(ArmDisplacement, rt::armDisplacement, Call, "rt::armDisplacement")                  \
  X(LockedFraction, rt::lockedIndicator, Call, "rt::lockedIndicator")                   \
  X(SpringEnergy, rt::springEnergy, Call, "rt::springEnergy")                           \
  X(StopEnergy, rt::stopEnergy, Call, "rt::stopEnergy")                                 \
  X(StrutSpringEnergy, rt::strutSpringEnergy, Call, "rt::strutSpringEnergy")            \
  X(HydraulicEnergy, rt::hydraulicEnergy, Call, "rt::hydraulicEnergy")                  \
  X(StopDissipation, rt::stopDissipation, Call, "rt::stopDissipation")                  \
  X(HydraulicDissipation, rt::hydraulicDissipation, Call, "rt::hydraulicDissipation")   \
  X(FrictionDissipation, rt::frictionDissipation, Call, "rt::frictionDissipation")      \
  X(ArmInfeasibility, ops::armInfeasibility, Call, "rt::armInfeasibility")              \
  X(MakeSpringCoupling, ops::springCoupling, Aggregate, "rt::SpringCoupling")           \
  X(MakeClutch, ops::clutch, Aggregate, "rt::ClutchParameters")                         \
  X(SpringCouplingTorque, rt::springCouplingTorque<T>, Call, "rt::springCouplingTorque") \
  X(SpringCouplingEnergy, rt::springCouplingEnergy, Call, "rt::springCouplingEnergy")   \
  X(SpringCouplingDissipation, rt::springCouplingDissipation, Call, "rt::springCouplingDissipation") \
  X(FrictionCouplingTorque, rt::frictionCouplingTorque<T>, Call, "rt::frictionCouplingTorque") \
  X(CouplingStuck, rt::couplingStuck, Call, "rt::couplingStuck")                        \
  X(CouplingGuard, rt::couplingGuard, Call, "rt::couplingGuard")                        \
  X(CouplingGuardName, rt::couplingGuardName, Call, "rt::couplingGuardName")            \
  X(CouplingModeAfterSwitch, rt::couplingModeAfterSwitch, Call, "rt::couplingModeAfterSwitch") \
  X(CouplingModeOf, rt::couplingModeOf, Call, "rt::couplingModeOf")                     \
  X(StuckFraction, rt::stuckIndicator, Call, "rt::stuckIndicator")                      \
  X(CouplingFrictionDissipation, rt::couplingFrictionDissipation, Call, "rt::couplingFrictionDissipation") \
  X(ClutchWindUp, rt::clutchWindUp<T>, Call, "rt::clutchWindUp")                        \
  X(ClutchTorque, rt::clutchTorque<T>, Call, "rt::clutchTorque")                        \
  X(ClutchHeld, rt::clutchHeld, Call, "rt::clutchHeld")                                 \
  X(ClutchHeldTorque, rt::clutchHeldTorque<T>, Call, "rt::clutchHeldTorque")            \
  X(ClutchHeldTorqueByPrescribed, rt::clutchHeldTorqueByPrescribed<T>, Call, "rt::clutchHeldTorqueByPrescribed") \
  X(ClutchGuard, rt::clutchGuard, Call, "rt::clutchGuard")                              \
  X(ClutchOverrunGuard, rt::clutchOverrunGuard, Call, "rt::clutchOverrunGuard")         \
  X(ClutchGuardName, rt::clutchGuardName, Call, "rt::clutchGuardName")                  \
  X(ClutchModeAfterSwitch, rt::clutchModeAfterSwitch, Call, "rt::clutchModeAfterSwitch") \
  X(ClutchOffsetAfterSwitch, rt::clutchOffsetAfterSwitch, Call, "rt::clutchOffsetAfterSwitch") \
  X(ClutchDrivenRateAfterSwitch, rt::clutchDrivenRateAfterSwitch, Call, "rt::clutchDrivenRateAfterSwitch") \
  X(ClutchModeOf, rt::clutchModeOf, Call, "rt::clutchModeOf")                           \
  X(EngagedFraction, rt::engagedIndicator, Call, "rt::engagedIndicator")                \
  X(EngagedWindUp, rt::engagedWindUp, Call, "rt::engagedWindUp")                        \
  X(ClutchEnergy, rt::clutchEnergy, Call, "rt::clutchEnergy")                           \
  X(ClutchDissipation, rt::clutchDissipation, Call, "rt::clutchDissipation")            \
  X(CapstanLimit, rt::capstanLimit<T>, Call, "rt::capstanLimit")                        \
  X(MakeSlipLink, ops::slipLink<T>, Aggregate, "rt::SlipLink")                          \
  X(SlipRate, rt::slipRate<T>, Call, "rt::slipRate<double>")                            \
  X(Slips, rt::slips, Call, "rt::slips")                                                \
  X(SlipGuard, rt::slipGuard, Call, "rt::slipGuard")                                    \
  X(SlipGuardName, rt::slipGuardName, Call, "rt::slipGuardName")                        \
  X(SlipModeAfterSwitch, rt::slipModeAfterSwitch, Call, "rt::slipModeAfterSwitch")      \
  X(SlipHaltGuard, rt::slipHaltGuard<T>, Call, "rt::slipHaltGuard<double>")             \
  X(SlipHaltGuardName, rt::slipHaltGuardName, Call, "rt::slipHaltGuardName")            \
  X(SlipHaltMessage, rt::slipHaltMessage<T>, Call, "rt::slipHaltMessage<double>")       \
  X(SlippingFraction, rt::slippingIndicator, Call, "rt::slippingIndicator")             \
  X(SlipDissipation, rt::slipDissipation, Call, "rt::slipDissipation")                  \
  X(CreepRate, rt::creepRate<T>, Call, "rt::creepRate")                                 \
  X(CreepDissipation, rt::creepDissipation, Call, "rt::creepDissipation")               \
  X(ArmInfeasibilityWithoutStops, ops::armInfeasibilityWithoutStops, Call, "rt::armInfeasibility")

enum class Kernel : std::uint16_t {
#define BELTC_EQ_KERNEL_ID(id, function, form, text) id,
  BELTC_EQ_KERNELS(BELTC_EQ_KERNEL_ID)
#undef BELTC_EQ_KERNEL_ID
  Count
};

// What the table says of a kernel.
struct KernelInfo {
  const char* name;  // "SpanTension", in `beltc ir --equations`
  Form form;
  const char* text;  // as the C++ printer writes it
  Type result;
  std::array<Type, 8> operands;
  int arity;
};

namespace detail {
template <class R, class... A>
constexpr KernelInfo kernelInfo(const char* name, R (*)(A...), Form form, const char* text) {
  static_assert(sizeof...(A) <= 8);
  return {name, form, text, typeOf<R>, {typeOf<A>...}, static_cast<int>(sizeof...(A))};
}
}  // namespace detail

namespace detail {
template <class T>
constexpr std::array<KernelInfo, static_cast<std::size_t>(Kernel::Count)> kernelTable() {
  return {{
#define BELTC_EQ_KERNEL_INFO(id, function, form, text) kernelInfo(#id, &function, Form::form, text),
      BELTC_EQ_KERNELS(BELTC_EQ_KERNEL_INFO)
#undef BELTC_EQ_KERNEL_INFO
  }};
}
}  // namespace detail

inline constexpr std::array<KernelInfo, static_cast<std::size_t>(Kernel::Count)> kKernels =
    detail::kernelTable<double>();

constexpr const KernelInfo& info(Kernel k) {
  return kKernels[static_cast<std::size_t>(k)];
}

}  // namespace beltc::eq
