equations of drive ThreePulley (4 states, 2 coordinates, 3 guards, 16 outputs)

slots (storage, type, unit, what)
  time t: double, s: time
  parameter crankSpeed_: double, rad/s: the analysis' engine speed
  parameter static_: bool: static equilibrium: crank frozen at its t = 0 position, loads at their mean
  state kAngle_Compressor [0]: double, rad: Compressor rotation deviation
  state kRate_Compressor [2]: double, rad/s: Compressor rotation rate
  state kAngle_Idler [1]: double, rad: Idler rotation deviation
  state kRate_Idler [3]: double, rad/s: Idler rotation rate
  mode mode_Crank__Idler: SpanMode: taut or slack
  mode mode_Idler__Compressor: SpanMode: taut or slack
  mode mode_Compressor__Crank: SpanMode: taut or slack
  parameter beltSpeed_: double, m/s: belt speed
  parameter centrifugal_: double, N: m' v^2, the centrifugal tension the belt carries itself
  parameter nominalSpeed_Crank: double, rad/s: nominal speed of Crank
  parameter nominalSpeed_Compressor: double, rad/s: nominal speed of Compressor
  parameter nominalSpeed_Idler: double, rad/s: nominal speed of Idler
  parameter harmonics_: list of HarmonicCoefficients: the engine orders at this speed

constants
  kSourcePositions: list of SourcePosition = [MakeSourcePosition("belt PK6", 5, 8), MakeSourcePosition("pulley Crank", 8, 10), MakeSourcePosition("pulley Compressor", 5, 10), MakeSourcePosition("pulley Idler", 15, 10), MakeSourcePosition("excitation Engine", 10, 14), MakeSourcePosition("analysis Sweep", 19, 12)]
  kSources: SourceTable = MakeSourceTable("three-pulley.belt", kSourcePositions)
  kMassPerLength: double [kg/m] = 0.1
  kCycleAngle: double [rad] = 12.566370614359172
  kParameters_Crank__Idler: SpanParameters = SpanParametersOf(350, 120000, 15, 0.17342145196024628)
  kDirectionX_Crank__Idler: double = 0.9995761393358399
  kDirectionY_Crank__Idler: double = 0.029112568942945758
  kParameters_Idler__Compressor: SpanParameters = SpanParametersOf(350, 120000, 15, 0.12932130528261768)
  kDirectionX_Idler__Compressor: double = 0.9636566776337976
  kDirectionY_Idler__Compressor: double = 0.2671437958324903
  kParameters_Compressor__Crank: SpanParameters = SpanParametersOf(350, 120000, 15, 0.3255288005691662)
  kDirectionX_Compressor__Crank: double = -0.9674737581638747
  kDirectionY_Compressor__Crank: double = -0.2529713961385128
  kRadius_Crank: double [m] = 0.08
  kRadius_Compressor: double [m] = 0.06
  kInertia_Compressor: double [kg*m^2] = 0.0012
  kLoadKeys_Compressor: list of double [rad] = [0, 0.7853981633974483, 1.5707963267948966, 3.141592653589793, 3.9269908169872414, 4.71238898038469]
  kLoadValues_Compressor: list of double [N*m] = [2, 7.5, 3, 2, 7.5, 3]
  kLoad_Compressor: LoadTorque [N*m] = MakeLoadTorque(OverAngle, 0, kLoadKeys_Compressor, kLoadValues_Compressor)
  kRadius_Idler: double [m] = 0.035
  kInertia_Idler: double [kg*m^2] = 4e-05
  kLoad_Idler: LoadTorque [N*m] = MakeLoadTorque(Constant, 0.05, [], [])
  kOrder2AmplitudeSpeeds: list of double [rad/s] = [65.97344572538566, 83.7758040957278, 125.66370614359172, 178.0235837034216]
  kOrder2AmplitudeValues: list of double [rad] = [0.024434609527920613, 0.016057029118347832, 0.00767944870877505, 0.004014257279586958]
  kOrder2Phase: double [rad] = 0
  kOrder4AmplitudeSpeeds: list of double [rad/s] = [65.97344572538566, 83.7758040957278, 125.66370614359172, 178.0235837034216]
  kOrder4AmplitudeValues: list of double [rad] = [0.002617993877991494, 0.001832595714594046, 0.0009948376736367678, 0.0005759586531581288]
  kOrder4Phase: double [rad] = 0
  kHubDirection_Crank: double [rad] = 0.14243350218318382
  kHubDirection_Compressor: double [rad] = -2.87850355009843
  kHubDirection_Idler: double [rad] = 1.720568610967791

operating point (from crankSpeed_)
  beltSpeed_ = kRadius_Crank * crankSpeed_
  centrifugal_ = kMassPerLength * beltSpeed_ * beltSpeed_
  nominalSpeed_Crank = beltSpeed_ / kRadius_Crank
  nominalSpeed_Compressor = beltSpeed_ / kRadius_Compressor
  nominalSpeed_Idler = beltSpeed_ / kRadius_Idler
  harmonics_ = [Harmonic(2, InterpolateClamped(kOrder2AmplitudeSpeeds, kOrder2AmplitudeValues, crankSpeed_), kOrder2Phase), Harmonic(4, InterpolateClamped(kOrder4AmplitudeSpeeds, kOrder4AmplitudeValues, crankSpeed_), kOrder4Phase)]

kinematics
  crank: CrankMotion [rad, rad/s] = static_ ? FrozenCrank(OrderExcitation(harmonics_, crankSpeed_, 0).angle) : OrderExcitation(harmonics_, crankSpeed_, t)
  u_Crank: double [m] = kRadius_Crank * crank.angle
  du_Crank: double [m/s] = kRadius_Crank * crank.rate
  u_Compressor: double [m] = kRadius_Compressor * kAngle_Compressor
  du_Compressor: double [m/s] = kRadius_Compressor * kRate_Compressor
  u_Idler: double [m] = kRadius_Idler * kAngle_Idler
  du_Idler: double [m/s] = kRadius_Idler * kRate_Idler
  stretch_Crank__Idler: double [m] = u_Idler - u_Crank
  stretchRate_Crank__Idler: double [m/s] = du_Idler - du_Crank
  tension_Crank__Idler: double [N] = SpanTension(kParameters_Crank__Idler, stretch_Crank__Idler, stretchRate_Crank__Idler)
  stretch_Idler__Compressor: double [m] = u_Compressor - u_Idler
  stretchRate_Idler__Compressor: double [m/s] = du_Compressor - du_Idler
  tension_Idler__Compressor: double [N] = SpanTension(kParameters_Idler__Compressor, stretch_Idler__Compressor, stretchRate_Idler__Compressor)
  stretch_Compressor__Crank: double [m] = u_Crank - u_Compressor
  stretchRate_Compressor__Crank: double [m/s] = du_Crank - du_Compressor
  tension_Compressor__Crank: double [N] = SpanTension(kParameters_Compressor__Crank, stretch_Compressor__Crank, stretchRate_Compressor__Crank)

rhs
  compute the kinematics
  d/dt kAngle_Compressor = kRate_Compressor
  d/dt kRate_Compressor = CoordinateAcceleration(kInertia_Compressor, BeltTorque(kRadius_Compressor, SpanForce(mode_Compressor__Crank, tension_Compressor__Crank), -1, SpanForce(mode_Idler__Compressor, tension_Idler__Compressor), 1), static_ ? kLoad_Compressor.mean() : kLoad_Compressor.at(t, nominalSpeed_Compressor * t + kAngle_Compressor))
  d/dt kAngle_Idler = kRate_Idler
  d/dt kRate_Idler = CoordinateAcceleration(kInertia_Idler, BeltTorque(kRadius_Idler, SpanForce(mode_Idler__Compressor, tension_Idler__Compressor), -1, SpanForce(mode_Crank__Idler, tension_Crank__Idler), 1), static_ ? kLoad_Idler.mean() : kLoad_Idler.at(t, nominalSpeed_Idler * t + kAngle_Idler))

guards
  kGuard_Crank__Idler = SpanGuard(mode_Crank__Idler, tension_Crank__Idler)
    label SpanGuardName("Crank->Idler", mode_Crank__Idler)
    on switch: mode_Crank__Idler = OtherSpanMode(mode_Crank__Idler)
  kGuard_Idler__Compressor = SpanGuard(mode_Idler__Compressor, tension_Idler__Compressor)
    label SpanGuardName("Idler->Compressor", mode_Idler__Compressor)
    on switch: mode_Idler__Compressor = OtherSpanMode(mode_Idler__Compressor)
  kGuard_Compressor__Crank = SpanGuard(mode_Compressor__Crank, tension_Compressor__Crank)
    label SpanGuardName("Compressor->Crank", mode_Compressor__Crank)
    on switch: mode_Compressor__Crank = OtherSpanMode(mode_Compressor__Crank)

after the switches

reset
  compute the kinematics
  mode_Crank__Idler = SpanModeOf(tension_Crank__Idler)
  mode_Idler__Compressor = SpanModeOf(tension_Idler__Compressor)
  mode_Compressor__Crank = SpanModeOf(tension_Compressor__Crank)

outputs
  compute the kinematics
  out 0 Crank.angle [deg] = crankSpeed_ * t + crank.angle
  out 1 Crank.speed [rpm] = nominalSpeed_Crank + crank.rate
  out 2 Compressor.speed [rpm] = nominalSpeed_Compressor + kRate_Compressor
  out 3 Idler.speed [rpm] = nominalSpeed_Idler + kRate_Idler
  out 4 Crank->Idler.force [N] = SpanForce(mode_Crank__Idler, tension_Crank__Idler)
  out 5 Idler->Compressor.force [N] = SpanForce(mode_Idler__Compressor, tension_Idler__Compressor)
  out 6 Compressor->Crank.force [N] = SpanForce(mode_Compressor__Crank, tension_Compressor__Crank)
  out 7 Crank.hub_load [N] = HubLoad(SpanForce(mode_Compressor__Crank, tension_Compressor__Crank), kDirectionX_Compressor__Crank, kDirectionY_Compressor__Crank, SpanForce(mode_Crank__Idler, tension_Crank__Idler), kDirectionX_Crank__Idler, kDirectionY_Crank__Idler, centrifugal_)
  out 8 Crank.hub_load_direction [deg] = HubLoadDirection(SpanForce(mode_Compressor__Crank, tension_Compressor__Crank), kDirectionX_Compressor__Crank, kDirectionY_Compressor__Crank, SpanForce(mode_Crank__Idler, tension_Crank__Idler), kDirectionX_Crank__Idler, kDirectionY_Crank__Idler, centrifugal_, kHubDirection_Crank)
  out 9 Crank.slip_margin [1] = SlipMargin(SpanForce(mode_Compressor__Crank, tension_Compressor__Crank), SpanForce(mode_Crank__Idler, tension_Crank__Idler), centrifugal_, 0.8, CurrentWrap(kDirectionX_Compressor__Crank, kDirectionY_Compressor__Crank, kDirectionX_Crank__Idler, kDirectionY_Crank__Idler, -1, 3.3682262922267303))
  out 10 Compressor.hub_load [N] = HubLoad(SpanForce(mode_Idler__Compressor, tension_Idler__Compressor), kDirectionX_Idler__Compressor, kDirectionY_Idler__Compressor, SpanForce(mode_Compressor__Crank, tension_Compressor__Crank), kDirectionX_Compressor__Crank, kDirectionY_Compressor__Crank, centrifugal_)
  out 11 Compressor.hub_load_direction [deg] = HubLoadDirection(SpanForce(mode_Idler__Compressor, tension_Idler__Compressor), kDirectionX_Idler__Compressor, kDirectionY_Idler__Compressor, SpanForce(mode_Compressor__Crank, tension_Compressor__Crank), kDirectionX_Compressor__Crank, kDirectionY_Compressor__Crank, centrifugal_, kHubDirection_Compressor)
  out 12 Compressor.slip_margin [1] = SlipMargin(SpanForce(mode_Idler__Compressor, tension_Idler__Compressor), SpanForce(mode_Compressor__Crank, tension_Compressor__Crank), centrifugal_, 0.8, CurrentWrap(kDirectionX_Idler__Compressor, kDirectionY_Idler__Compressor, kDirectionX_Compressor__Crank, kDirectionY_Compressor__Crank, -1, 3.1562702175692143))
  out 13 Idler.hub_load [N] = HubLoad(SpanForce(mode_Crank__Idler, tension_Crank__Idler), kDirectionX_Crank__Idler, kDirectionY_Crank__Idler, SpanForce(mode_Idler__Compressor, tension_Idler__Compressor), kDirectionX_Idler__Compressor, kDirectionY_Idler__Compressor, centrifugal_)
  out 14 Idler.hub_load_direction [deg] = HubLoadDirection(SpanForce(mode_Crank__Idler, tension_Crank__Idler), kDirectionX_Crank__Idler, kDirectionY_Crank__Idler, SpanForce(mode_Idler__Compressor, tension_Idler__Compressor), kDirectionX_Idler__Compressor, kDirectionY_Idler__Compressor, centrifugal_, kHubDirection_Idler)
  out 15 Idler.slip_margin [1] = SlipMargin(SpanForce(mode_Crank__Idler, tension_Crank__Idler), SpanForce(mode_Idler__Compressor, tension_Idler__Compressor), centrifugal_, 0.273616114660535, CurrentWrap(kDirectionX_Crank__Idler, kDirectionY_Crank__Idler, kDirectionX_Idler__Compressor, kDirectionY_Idler__Compressor, 1, 0.24131120261635858))

energy (returns e)
  compute the kinematics
  e: double [J] = 0
  e += 0.5 * kInertia_Compressor * kRate_Compressor * kRate_Compressor
  e += 0.5 * kInertia_Idler * kRate_Idler * kRate_Idler
  e += SpanStrainEnergy(kParameters_Crank__Idler, stretch_Crank__Idler)
  e += SpanStrainEnergy(kParameters_Idler__Compressor, stretch_Idler__Compressor)
  e += SpanStrainEnergy(kParameters_Compressor__Crank, stretch_Compressor__Crank)

dissipated power (returns p)
  compute the kinematics
  p: double [W] = 0
  p += SpanDissipation(kParameters_Crank__Idler, mode_Crank__Idler, stretch_Crank__Idler, stretchRate_Crank__Idler)
  p += SpanDissipation(kParameters_Idler__Compressor, mode_Idler__Compressor, stretch_Idler__Compressor, stretchRate_Idler__Compressor)
  p += SpanDissipation(kParameters_Compressor__Crank, mode_Compressor__Crank, stretch_Compressor__Crank, stretchRate_Compressor__Crank)

infeasibility
