equations of drive TwoPulley (2 states, 1 coordinates, 2 guards, 11 outputs)

slots (storage, type, unit, what)
  time t: double, s: time
  parameter crankSpeed_: double, rad/s: the analysis' engine speed
  parameter static_: bool: static equilibrium: crank frozen at its t = 0 position
  state kAngle_Alternator [0]: double, rad: Alternator rotation deviation
  state kRate_Alternator [1]: double, rad/s: Alternator rotation rate
  mode mode_Crank__Alternator: SpanMode: taut or slack
  mode mode_Alternator__Crank: SpanMode: taut or slack
  parameter beltSpeed_: double, m/s: belt speed
  parameter centrifugal_: double, N: m' v^2, the centrifugal tension the belt carries itself
  parameter nominalSpeed_Crank: double, rad/s: nominal speed of Crank
  parameter nominalSpeed_Alternator: double, rad/s: nominal speed of Alternator
  parameter harmonics_: list of HarmonicCoefficients: the engine orders at this speed

constants
  kSourcePositions: list of SourcePosition = [MakeSourcePosition("belt PK6", 3, 8), MakeSourcePosition("pulley Crank", 8, 10), MakeSourcePosition("pulley Alternator", 5, 10), MakeSourcePosition("excitation Engine", 9, 14), MakeSourcePosition("analysis Idle", 7, 12)]
  kSources: SourceTable = MakeSourceTable("two-pulley.belt", kSourcePositions)
  kMassPerLength: double [kg/m] = 0.1
  kCycleAngle: double [rad] = 12.566370614359172
  kParameters_Crank__Alternator: SpanParameters = SpanParametersOf(300, 120000, 15, 0.39653972058294495)
  kDirectionX_Crank__Alternator: double = 0.13125
  kDirectionY_Crank__Alternator: double = 0.9913493014573622
  kParameters_Alternator__Crank: SpanParameters = SpanParametersOf(300, 120000, 15, 0.39653972058294495)
  kDirectionX_Alternator__Crank: double = 0.13125
  kDirectionY_Alternator__Crank: double = -0.9913493014573622
  kRadius_Crank: double [m] = 0.08
  kRadius_Alternator: double [m] = 0.0275
  kInertia_Alternator: double [kg*m^2] = 0.0028
  kLoad_Alternator: LoadTorque [N*m] = MakeLoadTorque(Constant, 3, [], [])
  kOrder2Amplitude: double [rad] = 0.016057029118347832
  kOrder2Phase: double [rad] = 0
  kHubDirection_Crank: double [rad] = 1.5707963267948966
  kHubDirection_Alternator: double [rad] = -1.5707963267948966

operating point (from crankSpeed_)
  beltSpeed_ = kRadius_Crank * crankSpeed_
  centrifugal_ = kMassPerLength * beltSpeed_ * beltSpeed_
  nominalSpeed_Crank = beltSpeed_ / kRadius_Crank
  nominalSpeed_Alternator = beltSpeed_ / kRadius_Alternator
  harmonics_ = [Harmonic(2, kOrder2Amplitude, kOrder2Phase)]

kinematics
  crank: CrankMotion [rad, rad/s] = static_ ? FrozenCrank(OrderExcitation(harmonics_, crankSpeed_, 0).angle) : OrderExcitation(harmonics_, crankSpeed_, t)
  u_Crank: double [m] = kRadius_Crank * crank.angle
  du_Crank: double [m/s] = kRadius_Crank * crank.rate
  u_Alternator: double [m] = kRadius_Alternator * kAngle_Alternator
  du_Alternator: double [m/s] = kRadius_Alternator * kRate_Alternator
  stretch_Crank__Alternator: double [m] = u_Alternator - u_Crank
  stretchRate_Crank__Alternator: double [m/s] = du_Alternator - du_Crank
  tension_Crank__Alternator: double [N] = SpanTension(kParameters_Crank__Alternator, stretch_Crank__Alternator, stretchRate_Crank__Alternator)
  stretch_Alternator__Crank: double [m] = u_Crank - u_Alternator
  stretchRate_Alternator__Crank: double [m/s] = du_Crank - du_Alternator
  tension_Alternator__Crank: double [N] = SpanTension(kParameters_Alternator__Crank, stretch_Alternator__Crank, stretchRate_Alternator__Crank)

rhs
  compute the kinematics
  d/dt kAngle_Alternator = kRate_Alternator
  d/dt kRate_Alternator = CoordinateAcceleration(kInertia_Alternator, BeltTorque(kRadius_Alternator, SpanForce(mode_Alternator__Crank, tension_Alternator__Crank), -1, SpanForce(mode_Crank__Alternator, tension_Crank__Alternator), 1), static_ ? kLoad_Alternator.mean() : kLoad_Alternator.at(t, nominalSpeed_Alternator * t + kAngle_Alternator))

guards
  kGuard_Crank__Alternator = SpanGuard(mode_Crank__Alternator, tension_Crank__Alternator)
    label SpanGuardName("Crank->Alternator", mode_Crank__Alternator)
    on switch: mode_Crank__Alternator = OtherSpanMode(mode_Crank__Alternator)
  kGuard_Alternator__Crank = SpanGuard(mode_Alternator__Crank, tension_Alternator__Crank)
    label SpanGuardName("Alternator->Crank", mode_Alternator__Crank)
    on switch: mode_Alternator__Crank = OtherSpanMode(mode_Alternator__Crank)

after the switches

reset
  compute the kinematics
  mode_Crank__Alternator = SpanModeOf(tension_Crank__Alternator)
  mode_Alternator__Crank = SpanModeOf(tension_Alternator__Crank)

outputs
  compute the kinematics
  out 0 Crank.angle [deg] = crankSpeed_ * t + crank.angle
  out 1 Crank.speed [rpm] = nominalSpeed_Crank + crank.rate
  out 2 Alternator.speed [rpm] = nominalSpeed_Alternator + kRate_Alternator
  out 3 Crank->Alternator.force [N] = SpanForce(mode_Crank__Alternator, tension_Crank__Alternator)
  out 4 Alternator->Crank.force [N] = SpanForce(mode_Alternator__Crank, tension_Alternator__Crank)
  out 5 Crank.hub_load [N] = HubLoad(SpanForce(mode_Alternator__Crank, tension_Alternator__Crank), kDirectionX_Alternator__Crank, kDirectionY_Alternator__Crank, SpanForce(mode_Crank__Alternator, tension_Crank__Alternator), kDirectionX_Crank__Alternator, kDirectionY_Crank__Alternator, centrifugal_)
  out 6 Crank.hub_load_direction [deg] = HubLoadDirection(SpanForce(mode_Alternator__Crank, tension_Alternator__Crank), kDirectionX_Alternator__Crank, kDirectionY_Alternator__Crank, SpanForce(mode_Crank__Alternator, tension_Crank__Alternator), kDirectionX_Crank__Alternator, kDirectionY_Crank__Alternator, centrifugal_, kHubDirection_Crank)
  out 7 Crank.slip_margin [1] = SlipMargin(SpanForce(mode_Alternator__Crank, tension_Alternator__Crank), SpanForce(mode_Crank__Alternator, tension_Crank__Alternator), centrifugal_, 0.8, CurrentWrap(kDirectionX_Alternator__Crank, kDirectionY_Alternator__Crank, kDirectionX_Crank__Alternator, kDirectionY_Crank__Alternator, -1, 3.404852218670812))
  out 8 Alternator.hub_load [N] = HubLoad(SpanForce(mode_Crank__Alternator, tension_Crank__Alternator), kDirectionX_Crank__Alternator, kDirectionY_Crank__Alternator, SpanForce(mode_Alternator__Crank, tension_Alternator__Crank), kDirectionX_Alternator__Crank, kDirectionY_Alternator__Crank, centrifugal_)
  out 9 Alternator.hub_load_direction [deg] = HubLoadDirection(SpanForce(mode_Crank__Alternator, tension_Crank__Alternator), kDirectionX_Crank__Alternator, kDirectionY_Crank__Alternator, SpanForce(mode_Alternator__Crank, tension_Alternator__Crank), kDirectionX_Alternator__Crank, kDirectionY_Alternator__Crank, centrifugal_, kHubDirection_Alternator)
  out 10 Alternator.slip_margin [1] = SlipMargin(SpanForce(mode_Crank__Alternator, tension_Crank__Alternator), SpanForce(mode_Alternator__Crank, tension_Alternator__Crank), centrifugal_, 0.8, CurrentWrap(kDirectionX_Crank__Alternator, kDirectionY_Crank__Alternator, kDirectionX_Alternator__Crank, kDirectionY_Alternator__Crank, -1, 2.878333088508774))

energy (returns e)
  compute the kinematics
  e: double [J] = 0
  e += 0.5 * kInertia_Alternator * kRate_Alternator * kRate_Alternator
  e += SpanStrainEnergy(kParameters_Crank__Alternator, stretch_Crank__Alternator)
  e += SpanStrainEnergy(kParameters_Alternator__Crank, stretch_Alternator__Crank)

dissipated power (returns p)
  compute the kinematics
  p: double [W] = 0
  p += SpanDissipation(kParameters_Crank__Alternator, mode_Crank__Alternator, stretch_Crank__Alternator, stretchRate_Crank__Alternator)
  p += SpanDissipation(kParameters_Alternator__Crank, mode_Alternator__Crank, stretch_Alternator__Crank, stretchRate_Alternator__Crank)

infeasibility
