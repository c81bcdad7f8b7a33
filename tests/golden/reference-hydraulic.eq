equations of drive ReferenceHydraulic (15 states, 7 coordinates, 11 guards, 40 outputs)

slots (storage, type, unit, what)
  time t: double, s: time
  parameter crankSpeed_: double, rad/s: the analysis' engine speed
  parameter static_: bool: static equilibrium: crank frozen at its t = 0 position, check valves open, no stops
  mode halt_: std::string: set by a contact or clearance guard: the run ends there
  state kAngle_TensionerPulley [0]: double, rad: TensionerPulley rotation deviation
  state kRate_TensionerPulley [7]: double, rad/s: TensionerPulley rotation rate
  state kAngle_WaterPump [1]: double, rad: WaterPump rotation deviation
  state kRate_WaterPump [8]: double, rad/s: WaterPump rotation rate
  state kAngle_Alternator [2]: double, rad: Alternator rotation deviation
  state kRate_Alternator [9]: double, rad/s: Alternator rotation rate
  state kAngle_Idler [3]: double, rad: Idler rotation deviation
  state kRate_Idler [10]: double, rad/s: Idler rotation rate
  state kAngle_SteeringPump [4]: double, rad: SteeringPump rotation deviation
  state kRate_SteeringPump [11]: double, rad/s: SteeringPump rotation rate
  state kAngle_AC [5]: double, rad: AC rotation deviation
  state kRate_AC [12]: double, rad/s: AC rotation rate
  state kArmAngle_Tensioner [6]: double, rad: Tensioner arm angle deviation
  state kArmRate_Tensioner [13]: double, rad/s: Tensioner arm angle rate
  state kDamperForce_Tensioner [14]: double, N: Tensioner damper force
  mode mode_Crank__TensionerPulley: SpanMode: taut or slack
  mode mode_TensionerPulley__WaterPump: SpanMode: taut or slack
  mode mode_WaterPump__Alternator: SpanMode: taut or slack
  mode mode_Alternator__Idler: SpanMode: taut or slack
  mode mode_Idler__SteeringPump: SpanMode: taut or slack
  mode mode_SteeringPump__AC: SpanMode: taut or slack
  mode mode_AC__Crank: SpanMode: taut or slack
  mode stopMode_Tensioner: StopMode: free or at a stop
  mode valveMode_Tensioner: ValveMode: check valve open or closed
  parameter beltSpeed_: double, m/s: belt speed
  parameter centrifugal_: double, N: m' v^2, the centrifugal tension the belt carries itself
  parameter nominalSpeed_Crank: double, rad/s: nominal speed of Crank
  parameter nominalSpeed_TensionerPulley: double, rad/s: nominal speed of TensionerPulley
  parameter nominalSpeed_WaterPump: double, rad/s: nominal speed of WaterPump
  parameter nominalSpeed_Alternator: double, rad/s: nominal speed of Alternator
  parameter nominalSpeed_Idler: double, rad/s: nominal speed of Idler
  parameter nominalSpeed_SteeringPump: double, rad/s: nominal speed of SteeringPump
  parameter nominalSpeed_AC: double, rad/s: nominal speed of AC
  parameter harmonics_: list of HarmonicCoefficients: the engine orders at this speed

constants
  kSourcePositions: list of SourcePosition = [MakeSourcePosition("belt PK6", 7, 8), MakeSourcePosition("pulley Crank", 8, 10), MakeSourcePosition("tensioner Tensioner", 8, 13), MakeSourcePosition("pulley TensionerPulley", 15, 10), MakeSourcePosition("pulley WaterPump", 7, 10), MakeSourcePosition("pulley Alternator", 6, 10), MakeSourcePosition("pulley Idler", 6, 10), MakeSourcePosition("pulley SteeringPump", 7, 10), MakeSourcePosition("pulley AC", 6, 10), MakeSourcePosition("excitation CrankMotion", 11, 14), MakeSourcePosition("analysis Idle", 27, 12), MakeSourcePosition("analysis Sweep", 10, 12)]
  kSources: SourceTable = MakeSourceTable("reference-hydraulic.belt", kSourcePositions)
  kMassPerLength: double [kg/m] = 0.1
  kCycleAngle: double [rad] = 12.566370614359172
  kParameters_Crank__TensionerPulley: SpanParameters = SpanParametersOf(300, 120000, 15, 0.06062177826491071)
  kReference_Crank__TensionerPulley: SpanReference = MakeSpanReference(kParameters_Crank__TensionerPulley.length, 0.8799188678907321, MakePoint(0.6372136737724535, 0.7706871829461115))
  kParameters_TensionerPulley__WaterPump: SpanParameters = SpanParametersOf(300, 120000, 15, 0.13994284547628724)
  kReference_TensionerPulley__WaterPump: SpanReference = MakeSpanReference(kParameters_TensionerPulley__WaterPump.length, 2.5898395360605155, MakePoint(-0.8516068803024375, 0.5241810006300782))
  kParameters_WaterPump__Alternator: SpanParameters = SpanParametersOf(300, 120000, 15, 0.13955912725436484)
  kDirectionX_WaterPump__Alternator: double = 0.5449826394741923
  kDirectionY_WaterPump__Alternator: double = 0.8384473285017625
  kParameters_Alternator__Idler: SpanParameters = SpanParametersOf(300, 120000, 15, 0.11110243021644486)
  kDirectionX_Alternator__Idler: double = 0.5456661301205089
  kDirectionY_Alternator__Idler: double = -0.8380026697089382
  kParameters_Idler__SteeringPump: SpanParameters = SpanParametersOf(300, 120000, 15, 0.15102979838429234)
  kDirectionX_Idler__SteeringPump: double = 0.8545075741407167
  kDirectionY_Idler__SteeringPump: double = 0.5194389335967678
  kParameters_SteeringPump__AC: SpanParameters = SpanParametersOf(300, 120000, 15, 0.28901384049903217)
  kDirectionX_SteeringPump__AC: double = 0.31226889014778525
  kDirectionY_SteeringPump__AC: double = -0.9499937580036357
  kParameters_AC__Crank: SpanParameters = SpanParametersOf(300, 120000, 15, 0.3255288005691662)
  kDirectionX_AC__Crank: double = -0.9674737581638747
  kDirectionY_AC__Crank: double = -0.2529713961385128
  kRadius_Crank: double [m] = 0.08
  kSignedRadius_Crank: double [m] = -0.08
  kCenter_Crank: Point [m] = MakePoint(0, 0)
  kRadius_TensionerPulley: double [m] = 0.035
  kSignedRadius_TensionerPulley: double [m] = 0.035
  kInertia_TensionerPulley: double [kg*m^2] = 4e-05
  kLoad_TensionerPulley: LoadTorque [N*m] = MakeLoadTorque(Constant, 0.05, [], [])
  kRadius_WaterPump: double [m] = 0.055
  kSignedRadius_WaterPump: double [m] = -0.055
  kCenter_WaterPump: Point [m] = MakePoint(-0.122, 0.27)
  kInertia_WaterPump: double [kg*m^2] = 2e-04
  kLoad_WaterPump: LoadTorque [N*m] = MakeLoadTorque(Constant, 1.5, [], [])
  kRadius_Alternator: double [m] = 0.0275
  kCenter_Alternator: Point [m] = MakePoint(-0.069, 0.402)
  kInertia_Alternator: double [kg*m^2] = 0.0028
  kLoad_Alternator: LoadTorque [N*m] = MakeLoadTorque(Constant, 3, [], [])
  kRadius_Idler: double [m] = 0.035
  kCenter_Idler: Point [m] = MakePoint(0.044, 0.343)
  kInertia_Idler: double [kg*m^2] = 4e-05
  kLoad_Idler: LoadTorque [N*m] = MakeLoadTorque(Constant, 0.05, [], [])
  kRadius_SteeringPump: double [m] = 0.065
  kCenter_SteeringPump: Point [m] = MakePoint(0.225, 0.336)
  kInertia_SteeringPump: double [kg*m^2] = 3e-04
  kLoad_SteeringPump: LoadTorque [N*m] = MakeLoadTorque(Constant, 3, [], [])
  kRadius_AC: double [m] = 0.06
  kCenter_AC: Point [m] = MakePoint(0.32, 0.063)
  kInertia_AC: double [kg*m^2] = 0.0012
  kLoad_AC: LoadTorque [N*m] = MakeLoadTorque(Constant, 5, [], [])
  kPivot_Tensioner: Point [m] = MakePoint(-0.05, 0.2)
  kArmLength_Tensioner: double [m] = 0.08
  kNominalAngle_Tensioner: double [rad] = -1.5707963267948966
  kNominalDirection_Tensioner: Direction = MakeDirection(6.123233995736766e-17, -1)
  kInertia_Tensioner: double [kg*m^2] = 0.00111
  kIntoBelt_Tensioner: int = 1
  kStrutAttachment_Tensioner: double [m] = 0.06
  kStrutAnchor_Tensioner: Point [m] = MakePoint(-0.15, 0.14)
  kStrut_Tensioner: StrutParameters = MakeStrut(400, 15000, 0.1, 2e+06, 8000)
  kStops_Tensioner: StopParameters = MakeStops(-2.0943951023931953, -1.0471975511965976, 10000, 300)
  kOrder2AmplitudeSpeeds: list of double [rad/s] = [65.97344572538566, 73.30382858376184, 83.7758040957278, 104.71975511965977, 125.66370614359172, 146.60765716752368, 178.0235837034216]
  kOrder2AmplitudeValues: list of double [rad] = [0.024434609527920613, 0.020245819323134222, 0.016057029118347832, 0.010821041362364843, 0.00767944870877505, 0.005759586531581287, 0.004014257279586958]
  kOrder2Phase: double [rad] = 0
  kOrder4AmplitudeSpeeds: list of double [rad/s] = [65.97344572538566, 73.30382858376184, 83.7758040957278, 104.71975511965977, 125.66370614359172, 146.60765716752368, 178.0235837034216]
  kOrder4AmplitudeValues: list of double [rad] = [0.002617993877991494, 0.002234021442552742, 0.001832595714594046, 0.001308996938995747, 0.0009948376736367678, 0.0007853981633974482, 0.0005759586531581288]
  kOrder4Phase: double [rad] = 0
  kHubDirection_Crank: double [rad] = 0.5678345946961924
  kHubDirection_TensionerPulley: double [rad] = -2.977509778409066
  kHubDirection_WaterPump: double [rad] = 0.22133740011696695
  kHubDirection_Alternator: double [rad] = -1.5703886256351984
  kHubDirection_Idler: double [rad] = 1.3470871807673466
  kHubDirection_SteeringPump: double [rad] = -1.9243071689626199
  kHubDirection_AC: double [rad] = 2.6428598604785387

operating point (from crankSpeed_)
  beltSpeed_ = kRadius_Crank * crankSpeed_
  centrifugal_ = kMassPerLength * beltSpeed_ * beltSpeed_
  nominalSpeed_Crank = beltSpeed_ / kRadius_Crank
  nominalSpeed_TensionerPulley = beltSpeed_ / kRadius_TensionerPulley
  nominalSpeed_WaterPump = beltSpeed_ / kRadius_WaterPump
  nominalSpeed_Alternator = beltSpeed_ / kRadius_Alternator
  nominalSpeed_Idler = beltSpeed_ / kRadius_Idler
  nominalSpeed_SteeringPump = beltSpeed_ / kRadius_SteeringPump
  nominalSpeed_AC = beltSpeed_ / kRadius_AC
  harmonics_ = [Harmonic(2, InterpolateClamped(kOrder2AmplitudeSpeeds, kOrder2AmplitudeValues, crankSpeed_), kOrder2Phase), Harmonic(4, InterpolateClamped(kOrder4AmplitudeSpeeds, kOrder4AmplitudeValues, crankSpeed_), kOrder4Phase)]

kinematics
  crank: CrankMotion [rad, rad/s] = static_ ? FrozenCrank(OrderExcitation(harmonics_, crankSpeed_, 0).angle) : OrderExcitation(harmonics_, crankSpeed_, t)
  u_Crank: double [m] = kRadius_Crank * crank.angle
  du_Crank: double [m/s] = kRadius_Crank * crank.rate
  u_TensionerPulley: double [m] = kRadius_TensionerPulley * kAngle_TensionerPulley
  du_TensionerPulley: double [m/s] = kRadius_TensionerPulley * kRate_TensionerPulley
  u_WaterPump: double [m] = kRadius_WaterPump * kAngle_WaterPump
  du_WaterPump: double [m/s] = kRadius_WaterPump * kRate_WaterPump
  u_Alternator: double [m] = kRadius_Alternator * kAngle_Alternator
  du_Alternator: double [m/s] = kRadius_Alternator * kRate_Alternator
  u_Idler: double [m] = kRadius_Idler * kAngle_Idler
  du_Idler: double [m/s] = kRadius_Idler * kRate_Idler
  u_SteeringPump: double [m] = kRadius_SteeringPump * kAngle_SteeringPump
  du_SteeringPump: double [m/s] = kRadius_SteeringPump * kRate_SteeringPump
  u_AC: double [m] = kRadius_AC * kAngle_AC
  du_AC: double [m/s] = kRadius_AC * kRate_AC
  angle_Tensioner: double [rad] = kNominalAngle_Tensioner + kArmAngle_Tensioner
  rate_Tensioner: double [rad/s] = kArmRate_Tensioner
  direction_Tensioner: Direction = Rotated(kNominalDirection_Tensioner, kArmAngle_Tensioner)
  position_Tensioner: ArmPosition = ArmPositionOf(kPivot_Tensioner, kArmLength_Tensioner, direction_Tensioner)
  partials_Crank__TensionerPulley: SpanStretchPartials = SpanStretchPartials(kCenter_Crank, position_Tensioner.center, kSignedRadius_Crank, kSignedRadius_TensionerPulley, kReference_Crank__TensionerPulley, u_Crank, u_TensionerPulley)
  stretch_Crank__TensionerPulley: double [m] = partials_Crank__TensionerPulley.stretch
  stretchRate_Crank__TensionerPulley: double [m/s] = partials_Crank__TensionerPulley.byLeaving * du_Crank + partials_Crank__TensionerPulley.byArriving * du_TensionerPulley + partials_Crank__TensionerPulley.byArrivingCenter.x * (position_Tensioner.perAngle.x * rate_Tensioner) + partials_Crank__TensionerPulley.byArrivingCenter.y * (position_Tensioner.perAngle.y * rate_Tensioner)
  tension_Crank__TensionerPulley: double [N] = SpanTension(kParameters_Crank__TensionerPulley, stretch_Crank__TensionerPulley, stretchRate_Crank__TensionerPulley)
  partials_TensionerPulley__WaterPump: SpanStretchPartials = SpanStretchPartials(position_Tensioner.center, kCenter_WaterPump, kSignedRadius_TensionerPulley, kSignedRadius_WaterPump, kReference_TensionerPulley__WaterPump, u_TensionerPulley, u_WaterPump)
  stretch_TensionerPulley__WaterPump: double [m] = partials_TensionerPulley__WaterPump.stretch
  stretchRate_TensionerPulley__WaterPump: double [m/s] = partials_TensionerPulley__WaterPump.byLeaving * du_TensionerPulley + partials_TensionerPulley__WaterPump.byArriving * du_WaterPump + partials_TensionerPulley__WaterPump.byLeavingCenter.x * (position_Tensioner.perAngle.x * rate_Tensioner) + partials_TensionerPulley__WaterPump.byLeavingCenter.y * (position_Tensioner.perAngle.y * rate_Tensioner)
  tension_TensionerPulley__WaterPump: double [N] = SpanTension(kParameters_TensionerPulley__WaterPump, stretch_TensionerPulley__WaterPump, stretchRate_TensionerPulley__WaterPump)
  stretch_WaterPump__Alternator: double [m] = u_Alternator - u_WaterPump
  stretchRate_WaterPump__Alternator: double [m/s] = du_Alternator - du_WaterPump
  tension_WaterPump__Alternator: double [N] = SpanTension(kParameters_WaterPump__Alternator, stretch_WaterPump__Alternator, stretchRate_WaterPump__Alternator)
  stretch_Alternator__Idler: double [m] = u_Idler - u_Alternator
  stretchRate_Alternator__Idler: double [m/s] = du_Idler - du_Alternator
  tension_Alternator__Idler: double [N] = SpanTension(kParameters_Alternator__Idler, stretch_Alternator__Idler, stretchRate_Alternator__Idler)
  stretch_Idler__SteeringPump: double [m] = u_SteeringPump - u_Idler
  stretchRate_Idler__SteeringPump: double [m/s] = du_SteeringPump - du_Idler
  tension_Idler__SteeringPump: double [N] = SpanTension(kParameters_Idler__SteeringPump, stretch_Idler__SteeringPump, stretchRate_Idler__SteeringPump)
  stretch_SteeringPump__AC: double [m] = u_AC - u_SteeringPump
  stretchRate_SteeringPump__AC: double [m/s] = du_AC - du_SteeringPump
  tension_SteeringPump__AC: double [N] = SpanTension(kParameters_SteeringPump__AC, stretch_SteeringPump__AC, stretchRate_SteeringPump__AC)
  stretch_AC__Crank: double [m] = u_Crank - u_AC
  stretchRate_AC__Crank: double [m/s] = du_Crank - du_AC
  tension_AC__Crank: double [N] = SpanTension(kParameters_AC__Crank, stretch_AC__Crank, stretchRate_AC__Crank)
  belt_Tensioner: double [N*m] = ArmBeltTorque(position_Tensioner.perAngle, HubShare(SpanForce(mode_TensionerPulley__WaterPump, tension_TensionerPulley__WaterPump), centrifugal_), partials_TensionerPulley__WaterPump.byLeavingCenter, HubShare(SpanForce(mode_Crank__TensionerPulley, tension_Crank__TensionerPulley), centrifugal_), partials_Crank__TensionerPulley.byArrivingCenter)
  stop_Tensioner: double [N*m] = static_ ? 0 : StopTorque(kStops_Tensioner, stopMode_Tensioner, angle_Tensioner, rate_Tensioner)
  strut_Tensioner: StrutGeometry = StrutGeometryOf(kPivot_Tensioner, kStrutAttachment_Tensioner, direction_Tensioner, kStrutAnchor_Tensioner)
  strutForce_Tensioner: double [N] = StrutSpringForce(kStrut_Tensioner, strut_Tensioner.length)
  hydraulicForce_Tensioner: double [N] = kDamperForce_Tensioner
  spring_Tensioner: double [N*m] = StrutTorque(strutForce_Tensioner, hydraulicForce_Tensioner, strut_Tensioner.lengthPerAngle)
  other_Tensioner: double [N*m] = ArmOtherTorque(belt_Tensioner, spring_Tensioner, stop_Tensioner)

rhs
  compute the kinematics
  d/dt kAngle_TensionerPulley = kRate_TensionerPulley
  d/dt kRate_TensionerPulley = CoordinateAcceleration(kInertia_TensionerPulley, BeltTorque(kRadius_TensionerPulley, SpanForce(mode_TensionerPulley__WaterPump, tension_TensionerPulley__WaterPump), -1, SpanForce(mode_Crank__TensionerPulley, tension_Crank__TensionerPulley), 1), static_ ? kLoad_TensionerPulley.mean() : kLoad_TensionerPulley.at(t, nominalSpeed_TensionerPulley * t + kAngle_TensionerPulley))
  d/dt kAngle_WaterPump = kRate_WaterPump
  d/dt kRate_WaterPump = CoordinateAcceleration(kInertia_WaterPump, BeltTorque(kRadius_WaterPump, SpanForce(mode_WaterPump__Alternator, tension_WaterPump__Alternator), -1, SpanForce(mode_TensionerPulley__WaterPump, tension_TensionerPulley__WaterPump), 1), static_ ? kLoad_WaterPump.mean() : kLoad_WaterPump.at(t, nominalSpeed_WaterPump * t + kAngle_WaterPump))
  d/dt kAngle_Alternator = kRate_Alternator
  d/dt kRate_Alternator = CoordinateAcceleration(kInertia_Alternator, BeltTorque(kRadius_Alternator, SpanForce(mode_Alternator__Idler, tension_Alternator__Idler), -1, SpanForce(mode_WaterPump__Alternator, tension_WaterPump__Alternator), 1), static_ ? kLoad_Alternator.mean() : kLoad_Alternator.at(t, nominalSpeed_Alternator * t + kAngle_Alternator))
  d/dt kAngle_Idler = kRate_Idler
  d/dt kRate_Idler = CoordinateAcceleration(kInertia_Idler, BeltTorque(kRadius_Idler, SpanForce(mode_Idler__SteeringPump, tension_Idler__SteeringPump), -1, SpanForce(mode_Alternator__Idler, tension_Alternator__Idler), 1), static_ ? kLoad_Idler.mean() : kLoad_Idler.at(t, nominalSpeed_Idler * t + kAngle_Idler))
  d/dt kAngle_SteeringPump = kRate_SteeringPump
  d/dt kRate_SteeringPump = CoordinateAcceleration(kInertia_SteeringPump, BeltTorque(kRadius_SteeringPump, SpanForce(mode_SteeringPump__AC, tension_SteeringPump__AC), -1, SpanForce(mode_Idler__SteeringPump, tension_Idler__SteeringPump), 1), static_ ? kLoad_SteeringPump.mean() : kLoad_SteeringPump.at(t, nominalSpeed_SteeringPump * t + kAngle_SteeringPump))
  d/dt kAngle_AC = kRate_AC
  d/dt kRate_AC = CoordinateAcceleration(kInertia_AC, BeltTorque(kRadius_AC, SpanForce(mode_AC__Crank, tension_AC__Crank), -1, SpanForce(mode_SteeringPump__AC, tension_SteeringPump__AC), 1), static_ ? kLoad_AC.mean() : kLoad_AC.at(t, nominalSpeed_AC * t + kAngle_AC))
  d/dt kArmAngle_Tensioner = kArmRate_Tensioner
  d/dt kArmRate_Tensioner = CoordinateAcceleration(kInertia_Tensioner, other_Tensioner, 0)
  d/dt kDamperForce_Tensioner = static_ ? 0 : HydraulicForceRate(kStrut_Tensioner, valveMode_Tensioner, hydraulicForce_Tensioner, strut_Tensioner.lengthPerAngle * rate_Tensioner)

guards
  kGuard_Crank__TensionerPulley = SpanGuard(mode_Crank__TensionerPulley, tension_Crank__TensionerPulley)
    label SpanGuardName("Crank->TensionerPulley", mode_Crank__TensionerPulley)
    on switch: mode_Crank__TensionerPulley = OtherSpanMode(mode_Crank__TensionerPulley)
  kGuard_TensionerPulley__WaterPump = SpanGuard(mode_TensionerPulley__WaterPump, tension_TensionerPulley__WaterPump)
    label SpanGuardName("TensionerPulley->WaterPump", mode_TensionerPulley__WaterPump)
    on switch: mode_TensionerPulley__WaterPump = OtherSpanMode(mode_TensionerPulley__WaterPump)
  kGuard_WaterPump__Alternator = SpanGuard(mode_WaterPump__Alternator, tension_WaterPump__Alternator)
    label SpanGuardName("WaterPump->Alternator", mode_WaterPump__Alternator)
    on switch: mode_WaterPump__Alternator = OtherSpanMode(mode_WaterPump__Alternator)
  kGuard_Alternator__Idler = SpanGuard(mode_Alternator__Idler, tension_Alternator__Idler)
    label SpanGuardName("Alternator->Idler", mode_Alternator__Idler)
    on switch: mode_Alternator__Idler = OtherSpanMode(mode_Alternator__Idler)
  kGuard_Idler__SteeringPump = SpanGuard(mode_Idler__SteeringPump, tension_Idler__SteeringPump)
    label SpanGuardName("Idler->SteeringPump", mode_Idler__SteeringPump)
    on switch: mode_Idler__SteeringPump = OtherSpanMode(mode_Idler__SteeringPump)
  kGuard_SteeringPump__AC = SpanGuard(mode_SteeringPump__AC, tension_SteeringPump__AC)
    label SpanGuardName("SteeringPump->AC", mode_SteeringPump__AC)
    on switch: mode_SteeringPump__AC = OtherSpanMode(mode_SteeringPump__AC)
  kGuard_AC__Crank = SpanGuard(mode_AC__Crank, tension_AC__Crank)
    label SpanGuardName("AC->Crank", mode_AC__Crank)
    on switch: mode_AC__Crank = OtherSpanMode(mode_AC__Crank)
  kGuard_Tensioner_Valve = ValveGuard(valveMode_Tensioner, hydraulicForce_Tensioner, strut_Tensioner.lengthPerAngle * rate_Tensioner)
    label ValveGuardName("Tensioner", valveMode_Tensioner)
    on switch: valveMode_Tensioner = SwitchValve(valveMode_Tensioner)
    on switch: kDamperForce_Tensioner = DamperAfterSwitch(valveMode_Tensioner, kDamperForce_Tensioner)
  kGuard_Tensioner_Stop0 = StopGuard(kStops_Tensioner, stopMode_Tensioner, 0, angle_Tensioner)
    label StopGuardName("Tensioner", stopMode_Tensioner, 0)
    on switch: stopMode_Tensioner = SwitchStop(stopMode_Tensioner, 0)
  kGuard_Tensioner_Stop1 = StopGuard(kStops_Tensioner, stopMode_Tensioner, 1, angle_Tensioner)
    label StopGuardName("Tensioner", stopMode_Tensioner, 1)
    on switch: stopMode_Tensioner = SwitchStop(stopMode_Tensioner, 1)
  kGuard_TensionerPulley_Touches_WaterPump = ContactGuard(position_Tensioner.center, kCenter_WaterPump, kRadius_TensionerPulley + kRadius_WaterPump)  (halts)
    label ContactGuardName("TensionerPulley", "WaterPump")
    on switch: halt_ = Located(kSources, 2, ContactMessage("Tensioner", "TensionerPulley", "WaterPump", kNominalAngle_Tensioner + kArmAngle_Tensioner, t))

after the switches

reset
  halt_ = ""
  stopMode_Tensioner = StopModeOf(kStops_Tensioner, kNominalAngle_Tensioner + kArmAngle_Tensioner)
  compute the kinematics
  mode_Crank__TensionerPulley = SpanModeOf(tension_Crank__TensionerPulley)
  mode_TensionerPulley__WaterPump = SpanModeOf(tension_TensionerPulley__WaterPump)
  mode_WaterPump__Alternator = SpanModeOf(tension_WaterPump__Alternator)
  mode_Alternator__Idler = SpanModeOf(tension_Alternator__Idler)
  mode_Idler__SteeringPump = SpanModeOf(tension_Idler__SteeringPump)
  mode_SteeringPump__AC = SpanModeOf(tension_SteeringPump__AC)
  mode_AC__Crank = SpanModeOf(tension_AC__Crank)
  compute the kinematics
  valveMode_Tensioner = ValveModeOf(hydraulicForce_Tensioner, strut_Tensioner.lengthPerAngle * rate_Tensioner)

outputs
  compute the kinematics
  out 0 Crank.angle [deg] = crankSpeed_ * t + crank.angle
  out 1 Crank.speed [rpm] = nominalSpeed_Crank + crank.rate
  out 2 TensionerPulley.speed [rpm] = nominalSpeed_TensionerPulley + kRate_TensionerPulley
  out 3 WaterPump.speed [rpm] = nominalSpeed_WaterPump + kRate_WaterPump
  out 4 Alternator.speed [rpm] = nominalSpeed_Alternator + kRate_Alternator
  out 5 Idler.speed [rpm] = nominalSpeed_Idler + kRate_Idler
  out 6 SteeringPump.speed [rpm] = nominalSpeed_SteeringPump + kRate_SteeringPump
  out 7 AC.speed [rpm] = nominalSpeed_AC + kRate_AC
  out 8 Crank->TensionerPulley.force [N] = SpanForce(mode_Crank__TensionerPulley, tension_Crank__TensionerPulley)
  out 9 TensionerPulley->WaterPump.force [N] = SpanForce(mode_TensionerPulley__WaterPump, tension_TensionerPulley__WaterPump)
  out 10 WaterPump->Alternator.force [N] = SpanForce(mode_WaterPump__Alternator, tension_WaterPump__Alternator)
  out 11 Alternator->Idler.force [N] = SpanForce(mode_Alternator__Idler, tension_Alternator__Idler)
  out 12 Idler->SteeringPump.force [N] = SpanForce(mode_Idler__SteeringPump, tension_Idler__SteeringPump)
  out 13 SteeringPump->AC.force [N] = SpanForce(mode_SteeringPump__AC, tension_SteeringPump__AC)
  out 14 AC->Crank.force [N] = SpanForce(mode_AC__Crank, tension_AC__Crank)
  out 15 Crank.hub_load [N] = HubLoad(SpanForce(mode_AC__Crank, tension_AC__Crank), kDirectionX_AC__Crank, kDirectionY_AC__Crank, SpanForce(mode_Crank__TensionerPulley, tension_Crank__TensionerPulley), partials_Crank__TensionerPulley.unit.x, partials_Crank__TensionerPulley.unit.y, centrifugal_)
  out 16 Crank.hub_load_direction [deg] = HubLoadDirection(SpanForce(mode_AC__Crank, tension_AC__Crank), kDirectionX_AC__Crank, kDirectionY_AC__Crank, SpanForce(mode_Crank__TensionerPulley, tension_Crank__TensionerPulley), partials_Crank__TensionerPulley.unit.x, partials_Crank__TensionerPulley.unit.y, centrifugal_, kHubDirection_Crank)
  out 17 Crank.slip_margin [1] = SlipMargin(SpanForce(mode_AC__Crank, tension_AC__Crank), SpanForce(mode_Crank__TensionerPulley, tension_Crank__TensionerPulley), centrifugal_, 0.8, CurrentWrap(kDirectionX_AC__Crank, kDirectionY_AC__Crank, partials_Crank__TensionerPulley.unit.x, partials_Crank__TensionerPulley.unit.y, -1, 2.5174241072007133))
  out 18 TensionerPulley.hub_load [N] = HubLoad(SpanForce(mode_Crank__TensionerPulley, tension_Crank__TensionerPulley), partials_Crank__TensionerPulley.unit.x, partials_Crank__TensionerPulley.unit.y, SpanForce(mode_TensionerPulley__WaterPump, tension_TensionerPulley__WaterPump), partials_TensionerPulley__WaterPump.unit.x, partials_TensionerPulley__WaterPump.unit.y, centrifugal_)
  out 19 TensionerPulley.hub_load_direction [deg] = HubLoadDirection(SpanForce(mode_Crank__TensionerPulley, tension_Crank__TensionerPulley), partials_Crank__TensionerPulley.unit.x, partials_Crank__TensionerPulley.unit.y, SpanForce(mode_TensionerPulley__WaterPump, tension_TensionerPulley__WaterPump), partials_TensionerPulley__WaterPump.unit.x, partials_TensionerPulley__WaterPump.unit.y, centrifugal_, kHubDirection_TensionerPulley)
  out 20 TensionerPulley.slip_margin [1] = SlipMargin(SpanForce(mode_Crank__TensionerPulley, tension_Crank__TensionerPulley), SpanForce(mode_TensionerPulley__WaterPump, tension_TensionerPulley__WaterPump), centrifugal_, 0.273616114660535, CurrentWrap(partials_Crank__TensionerPulley.unit.x, partials_Crank__TensionerPulley.unit.y, partials_TensionerPulley__WaterPump.unit.x, partials_TensionerPulley__WaterPump.unit.y, 1, 1.7099206681697834))
  out 21 WaterPump.hub_load [N] = HubLoad(SpanForce(mode_TensionerPulley__WaterPump, tension_TensionerPulley__WaterPump), partials_TensionerPulley__WaterPump.unit.x, partials_TensionerPulley__WaterPump.unit.y, SpanForce(mode_WaterPump__Alternator, tension_WaterPump__Alternator), kDirectionX_WaterPump__Alternator, kDirectionY_WaterPump__Alternator, centrifugal_)
  out 22 WaterPump.hub_load_direction [deg] = HubLoadDirection(SpanForce(mode_TensionerPulley__WaterPump, tension_TensionerPulley__WaterPump), partials_TensionerPulley__WaterPump.unit.x, partials_TensionerPulley__WaterPump.unit.y, SpanForce(mode_WaterPump__Alternator, tension_WaterPump__Alternator), kDirectionX_WaterPump__Alternator, kDirectionY_WaterPump__Alternator, centrifugal_, kHubDirection_WaterPump)
  out 23 WaterPump.slip_margin [1] = SlipMargin(SpanForce(mode_TensionerPulley__WaterPump, tension_TensionerPulley__WaterPump), SpanForce(mode_WaterPump__Alternator, tension_WaterPump__Alternator), centrifugal_, 0.8, CurrentWrap(partials_TensionerPulley__WaterPump.unit.x, partials_TensionerPulley__WaterPump.unit.y, kDirectionX_WaterPump__Alternator, kDirectionY_WaterPump__Alternator, -1, 1.595411618297304))
  out 24 Alternator.hub_load [N] = HubLoad(SpanForce(mode_WaterPump__Alternator, tension_WaterPump__Alternator), kDirectionX_WaterPump__Alternator, kDirectionY_WaterPump__Alternator, SpanForce(mode_Alternator__Idler, tension_Alternator__Idler), kDirectionX_Alternator__Idler, kDirectionY_Alternator__Idler, centrifugal_)
  out 25 Alternator.hub_load_direction [deg] = HubLoadDirection(SpanForce(mode_WaterPump__Alternator, tension_WaterPump__Alternator), kDirectionX_WaterPump__Alternator, kDirectionY_WaterPump__Alternator, SpanForce(mode_Alternator__Idler, tension_Alternator__Idler), kDirectionX_Alternator__Idler, kDirectionY_Alternator__Idler, centrifugal_, kHubDirection_Alternator)
  out 26 Alternator.slip_margin [1] = SlipMargin(SpanForce(mode_WaterPump__Alternator, tension_WaterPump__Alternator), SpanForce(mode_Alternator__Idler, tension_Alternator__Idler), centrifugal_, 0.8, CurrentWrap(kDirectionX_WaterPump__Alternator, kDirectionY_WaterPump__Alternator, kDirectionX_Alternator__Idler, kDirectionY_Alternator__Idler, -1, 1.988040433207027))
  out 27 Idler.hub_load [N] = HubLoad(SpanForce(mode_Alternator__Idler, tension_Alternator__Idler), kDirectionX_Alternator__Idler, kDirectionY_Alternator__Idler, SpanForce(mode_Idler__SteeringPump, tension_Idler__SteeringPump), kDirectionX_Idler__SteeringPump, kDirectionY_Idler__SteeringPump, centrifugal_)
  out 28 Idler.hub_load_direction [deg] = HubLoadDirection(SpanForce(mode_Alternator__Idler, tension_Alternator__Idler), kDirectionX_Alternator__Idler, kDirectionY_Alternator__Idler, SpanForce(mode_Idler__SteeringPump, tension_Idler__SteeringPump), kDirectionX_Idler__SteeringPump, kDirectionY_Idler__SteeringPump, centrifugal_, kHubDirection_Idler)
  out 29 Idler.slip_margin [1] = SlipMargin(SpanForce(mode_Alternator__Idler, tension_Alternator__Idler), SpanForce(mode_Idler__SteeringPump, tension_Idler__SteeringPump), centrifugal_, 0.273616114660535, CurrentWrap(kDirectionX_Alternator__Idler, kDirectionY_Alternator__Idler, kDirectionX_Idler__SteeringPump, kDirectionY_Idler__SteeringPump, 1, 1.5398067388325307))
  out 30 SteeringPump.hub_load [N] = HubLoad(SpanForce(mode_Idler__SteeringPump, tension_Idler__SteeringPump), kDirectionX_Idler__SteeringPump, kDirectionY_Idler__SteeringPump, SpanForce(mode_SteeringPump__AC, tension_SteeringPump__AC), kDirectionX_SteeringPump__AC, kDirectionY_SteeringPump__AC, centrifugal_)
  out 31 SteeringPump.hub_load_direction [deg] = HubLoadDirection(SpanForce(mode_Idler__SteeringPump, tension_Idler__SteeringPump), kDirectionX_Idler__SteeringPump, kDirectionY_Idler__SteeringPump, SpanForce(mode_SteeringPump__AC, tension_SteeringPump__AC), kDirectionX_SteeringPump__AC, kDirectionY_SteeringPump__AC, centrifugal_, kHubDirection_SteeringPump)
  out 32 SteeringPump.slip_margin [1] = SlipMargin(SpanForce(mode_Idler__SteeringPump, tension_Idler__SteeringPump), SpanForce(mode_SteeringPump__AC, tension_SteeringPump__AC), centrifugal_, 0.8, CurrentWrap(kDirectionX_Idler__SteeringPump, kDirectionY_Idler__SteeringPump, kDirectionX_SteeringPump__AC, kDirectionY_SteeringPump__AC, -1, 1.7994101311128774))
  out 33 AC.hub_load [N] = HubLoad(SpanForce(mode_SteeringPump__AC, tension_SteeringPump__AC), kDirectionX_SteeringPump__AC, kDirectionY_SteeringPump__AC, SpanForce(mode_AC__Crank, tension_AC__Crank), kDirectionX_AC__Crank, kDirectionY_AC__Crank, centrifugal_)
  out 34 AC.hub_load_direction [deg] = HubLoadDirection(SpanForce(mode_SteeringPump__AC, tension_SteeringPump__AC), kDirectionX_SteeringPump__AC, kDirectionY_SteeringPump__AC, SpanForce(mode_AC__Crank, tension_AC__Crank), kDirectionX_AC__Crank, kDirectionY_AC__Crank, centrifugal_, kHubDirection_AC)
  out 35 AC.slip_margin [1] = SlipMargin(SpanForce(mode_SteeringPump__AC, tension_SteeringPump__AC), SpanForce(mode_AC__Crank, tension_AC__Crank), centrifugal_, 0.8, CurrentWrap(kDirectionX_SteeringPump__AC, kDirectionY_SteeringPump__AC, kDirectionX_AC__Crank, kDirectionY_AC__Crank, -1, 1.632626424363979))
  out 36 Tensioner.angle [deg] = angle_Tensioner
  out 37 Tensioner.displacement [mm] = ArmDisplacement(kArmLength_Tensioner, kIntoBelt_Tensioner, angle_Tensioner, kNominalAngle_Tensioner)
  out 38 Tensioner.belt_torque [N*m] = belt_Tensioner
  out 39 Tensioner.strut_force [N] = strutForce_Tensioner + hydraulicForce_Tensioner

energy (returns e)
  compute the kinematics
  e: double [J] = 0
  e += 0.5 * kInertia_TensionerPulley * kRate_TensionerPulley * kRate_TensionerPulley
  e += 0.5 * kInertia_WaterPump * kRate_WaterPump * kRate_WaterPump
  e += 0.5 * kInertia_Alternator * kRate_Alternator * kRate_Alternator
  e += 0.5 * kInertia_Idler * kRate_Idler * kRate_Idler
  e += 0.5 * kInertia_SteeringPump * kRate_SteeringPump * kRate_SteeringPump
  e += 0.5 * kInertia_AC * kRate_AC * kRate_AC
  e += SpanStrainEnergy(kParameters_Crank__TensionerPulley, stretch_Crank__TensionerPulley)
  e += SpanStrainEnergy(kParameters_TensionerPulley__WaterPump, stretch_TensionerPulley__WaterPump)
  e += SpanStrainEnergy(kParameters_WaterPump__Alternator, stretch_WaterPump__Alternator)
  e += SpanStrainEnergy(kParameters_Alternator__Idler, stretch_Alternator__Idler)
  e += SpanStrainEnergy(kParameters_Idler__SteeringPump, stretch_Idler__SteeringPump)
  e += SpanStrainEnergy(kParameters_SteeringPump__AC, stretch_SteeringPump__AC)
  e += SpanStrainEnergy(kParameters_AC__Crank, stretch_AC__Crank)
  e += CentrifugalEnergy(centrifugal_, stretch_Crank__TensionerPulley)
  e += CentrifugalEnergy(centrifugal_, stretch_TensionerPulley__WaterPump)
  e += CentrifugalEnergy(centrifugal_, stretch_WaterPump__Alternator)
  e += CentrifugalEnergy(centrifugal_, stretch_Alternator__Idler)
  e += CentrifugalEnergy(centrifugal_, stretch_Idler__SteeringPump)
  e += CentrifugalEnergy(centrifugal_, stretch_SteeringPump__AC)
  e += CentrifugalEnergy(centrifugal_, stretch_AC__Crank)
  e += 0.5 * kInertia_Tensioner * rate_Tensioner * rate_Tensioner
  e += StopEnergy(kStops_Tensioner, stopMode_Tensioner, angle_Tensioner)
  e += StrutSpringEnergy(kStrut_Tensioner, strut_Tensioner.length) + HydraulicEnergy(kStrut_Tensioner, valveMode_Tensioner, hydraulicForce_Tensioner)

dissipated power (returns p)
  compute the kinematics
  p: double [W] = 0
  p += SpanDissipation(kParameters_Crank__TensionerPulley, mode_Crank__TensionerPulley, stretch_Crank__TensionerPulley, stretchRate_Crank__TensionerPulley)
  p += SpanDissipation(kParameters_TensionerPulley__WaterPump, mode_TensionerPulley__WaterPump, stretch_TensionerPulley__WaterPump, stretchRate_TensionerPulley__WaterPump)
  p += SpanDissipation(kParameters_WaterPump__Alternator, mode_WaterPump__Alternator, stretch_WaterPump__Alternator, stretchRate_WaterPump__Alternator)
  p += SpanDissipation(kParameters_Alternator__Idler, mode_Alternator__Idler, stretch_Alternator__Idler, stretchRate_Alternator__Idler)
  p += SpanDissipation(kParameters_Idler__SteeringPump, mode_Idler__SteeringPump, stretch_Idler__SteeringPump, stretchRate_Idler__SteeringPump)
  p += SpanDissipation(kParameters_SteeringPump__AC, mode_SteeringPump__AC, stretch_SteeringPump__AC, stretchRate_SteeringPump__AC)
  p += SpanDissipation(kParameters_AC__Crank, mode_AC__Crank, stretch_AC__Crank, stretchRate_AC__Crank)
  p += StopDissipation(kStops_Tensioner, stopMode_Tensioner, angle_Tensioner, rate_Tensioner)
  p += HydraulicDissipation(kStrut_Tensioner, valveMode_Tensioner, hydraulicForce_Tensioner)

infeasibility
  compute the kinematics
  return if not empty: Located(kSources, 2, ArmInfeasibility("Tensioner", kStops_Tensioner, angle_Tensioner, MakePulleyDisc("TensionerPulley", position_Tensioner.center, kRadius_TensionerPulley), [MakePulleyDisc("Crank", kCenter_Crank, kRadius_Crank), MakePulleyDisc("WaterPump", kCenter_WaterPump, kRadius_WaterPump), MakePulleyDisc("Alternator", kCenter_Alternator, kRadius_Alternator), MakePulleyDisc("Idler", kCenter_Idler, kRadius_Idler), MakePulleyDisc("SteeringPump", kCenter_SteeringPump, kRadius_SteeringPump), MakePulleyDisc("AC", kCenter_AC, kRadius_AC)]))
