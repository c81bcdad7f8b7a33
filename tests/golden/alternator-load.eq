equations of drive AlternatorLoad (10 states, 5 coordinates, 7 guards, 31 outputs)

slots (storage, type, unit, what)
  time t: double, s: time
  parameter crankSpeed_: double, rad/s: the analysis' engine speed
  parameter static_: bool: static equilibrium: crank frozen at its t = 0 position
  state kAngle_WaterPump [0]: double, rad: WaterPump rotation deviation
  state kRate_WaterPump [5]: double, rad/s: WaterPump rotation rate
  state kAngle_Alternator [1]: double, rad: Alternator rotation deviation
  state kRate_Alternator [6]: double, rad/s: Alternator rotation rate
  state kAngle_Idler [2]: double, rad: Idler rotation deviation
  state kRate_Idler [7]: double, rad/s: Idler rotation rate
  state kAngle_AC [3]: double, rad: AC rotation deviation
  state kRate_AC [8]: double, rad/s: AC rotation rate
  state kAngle_AlternatorRotor [4]: double, rad: AlternatorRotor rotation deviation
  state kRate_AlternatorRotor [9]: double, rad/s: AlternatorRotor rotation rate
  mode mode_Crank__WaterPump: SpanMode: taut or slack
  mode mode_WaterPump__Alternator: SpanMode: taut or slack
  mode mode_Alternator__Idler: SpanMode: taut or slack
  mode mode_Idler__AC: SpanMode: taut or slack
  mode mode_AC__Crank: SpanMode: taut or slack
  mode clutchMode_OAP: ClutchMode: engaged, free-wheeling or held by its drag
  mode clutchOffset_OAP: double, rad: the relative rotation at which it engaged: the wind-up is counted from it
  parameter beltSpeed_: double, m/s: belt speed
  parameter centrifugal_: double, N: m' v^2, the centrifugal tension the belt carries itself
  parameter nominalSpeed_Crank: double, rad/s: nominal speed of Crank
  parameter nominalSpeed_WaterPump: double, rad/s: nominal speed of WaterPump
  parameter nominalSpeed_Alternator: double, rad/s: nominal speed of Alternator
  parameter nominalSpeed_Idler: double, rad/s: nominal speed of Idler
  parameter nominalSpeed_AC: double, rad/s: nominal speed of AC
  parameter harmonics_: list of HarmonicCoefficients: the engine orders at this speed

constants
  kSourcePositions: list of SourcePosition = [MakeSourcePosition("belt PK6", 9, 8), MakeSourcePosition("pulley Crank", 8, 10), MakeSourcePosition("pulley WaterPump", 5, 10), MakeSourcePosition("pulley Alternator", 6, 10), MakeSourcePosition("pulley Idler", 5, 10), MakeSourcePosition("pulley AC", 7, 10), MakeSourcePosition("rotor AlternatorRotor", 6, 9), MakeSourcePosition("clutch OAP", 10, 10), MakeSourcePosition("excitation Engine", 11, 14), MakeSourcePosition("analysis Sweep", 19, 12)]
  kSources: SourceTable = MakeSourceTable("alternator-load.belt", kSourcePositions)
  kMassPerLength: double [kg/m] = 0.1
  kCycleAngle: double [rad] = 12.566370614359172
  kParameters_Crank__WaterPump: SpanParameters = SpanParametersOf(350, 120000, 15, 0.2952270312827062)
  kDirectionX_Crank__WaterPump: double = -0.3334058349641183
  kDirectionY_Crank__WaterPump: double = 0.9427834052484585
  kParameters_WaterPump__Alternator: SpanParameters = SpanParametersOf(350, 120000, 15, 0.13955912725436484)
  kDirectionX_WaterPump__Alternator: double = 0.5449826394741923
  kDirectionY_WaterPump__Alternator: double = 0.8384473285017625
  kParameters_Alternator__Idler: SpanParameters = SpanParametersOf(350, 120000, 15, 0.11110243021644486)
  kDirectionX_Alternator__Idler: double = 0.5456661301205089
  kDirectionY_Alternator__Idler: double = -0.8380026697089382
  kParameters_Idler__AC: SpanParameters = SpanParametersOf(350, 120000, 15, 0.38151146771755107)
  kDirectionX_Idler__AC: double = 0.8532835957072514
  kDirectionY_Idler__AC: double = -0.5214471260798202
  kParameters_AC__Crank: SpanParameters = SpanParametersOf(350, 120000, 15, 0.3255288005691662)
  kDirectionX_AC__Crank: double = -0.9674737581638747
  kDirectionY_AC__Crank: double = -0.2529713961385128
  kRadius_Crank: double [m] = 0.08
  kRadius_WaterPump: double [m] = 0.055
  kInertia_WaterPump: double [kg*m^2] = 2e-04
  kLoad_WaterPump: LoadTorque [N*m] = MakeLoadTorque(Constant, 1.5, [], [])
  kRadius_Alternator: double [m] = 0.0275
  kInertia_Alternator: double [kg*m^2] = 1e-04
  kLoad_Alternator: LoadTorque [N*m] = MakeLoadTorque(None, 0, [], [])
  kRadius_Idler: double [m] = 0.035
  kInertia_Idler: double [kg*m^2] = 4e-05
  kLoad_Idler: LoadTorque [N*m] = MakeLoadTorque(Constant, 0.05, [], [])
  kRadius_AC: double [m] = 0.06
  kInertia_AC: double [kg*m^2] = 0.0012
  kLoad_AC: LoadTorque [N*m] = MakeLoadTorque(Constant, 5, [], [])
  kInertia_AlternatorRotor: double [kg*m^2] = 0.0027
  kLoadKeys_AlternatorRotor: list of double [rad/s] = [188.49555921538757, 251.32741228718345, 376.99111843077515, 628.3185307179587]
  kLoadValues_AlternatorRotor: list of double [N*m] = [4.2, 3.6, 3, 2.3]
  kLoad_AlternatorRotor: LoadTorque [N*m] = MakeLoadTorque(OverSpeed, 0, kLoadKeys_AlternatorRotor, kLoadValues_AlternatorRotor)
  kClutch_OAP: ClutchParameters = MakeClutch(2000, 1.5, 0.002, 0.05)
  kOrder2AmplitudeSpeeds: list of double [rad/s] = [73.30382858376184, 83.7758040957278, 125.66370614359172, 178.0235837034216]
  kOrder2AmplitudeValues: list of double [rad] = [0.020245819323134222, 0.016057029118347832, 0.00767944870877505, 0.004014257279586958]
  kOrder2Phase: double [rad] = 0
  kOrder4AmplitudeSpeeds: list of double [rad/s] = [73.30382858376184, 83.7758040957278, 125.66370614359172, 178.0235837034216]
  kOrder4AmplitudeValues: list of double [rad] = [0.002234021442552742, 0.001832595714594046, 0.0009948376736367678, 0.0005759586531581288]
  kOrder4Phase: double [rad] = 0
  kHubDirection_Crank: double [rad] = 1.0832302291941578
  kHubDirection_WaterPump: double [rad] = -0.11822729946995937
  kHubDirection_Alternator: double [rad] = -1.5703886256351984
  kHubDirection_Idler: double [rad] = 0.7997170574249922
  kHubDirection_AC: double [rad] = 2.9951948026926227

operating point (from crankSpeed_)
  beltSpeed_ = kRadius_Crank * crankSpeed_
  centrifugal_ = kMassPerLength * beltSpeed_ * beltSpeed_
  nominalSpeed_Crank = beltSpeed_ / kRadius_Crank
  nominalSpeed_WaterPump = beltSpeed_ / kRadius_WaterPump
  nominalSpeed_Alternator = beltSpeed_ / kRadius_Alternator
  nominalSpeed_Idler = beltSpeed_ / kRadius_Idler
  nominalSpeed_AC = beltSpeed_ / kRadius_AC
  harmonics_ = [Harmonic(2, InterpolateClamped(kOrder2AmplitudeSpeeds, kOrder2AmplitudeValues, crankSpeed_), kOrder2Phase), Harmonic(4, InterpolateClamped(kOrder4AmplitudeSpeeds, kOrder4AmplitudeValues, crankSpeed_), kOrder4Phase)]

kinematics
  crank: CrankMotion [rad, rad/s] = static_ ? FrozenCrank(OrderExcitation(harmonics_, crankSpeed_, 0).angle) : OrderExcitation(harmonics_, crankSpeed_, t)
  u_Crank: double [m] = kRadius_Crank * crank.angle
  du_Crank: double [m/s] = kRadius_Crank * crank.rate
  u_WaterPump: double [m] = kRadius_WaterPump * kAngle_WaterPump
  du_WaterPump: double [m/s] = kRadius_WaterPump * kRate_WaterPump
  u_Alternator: double [m] = kRadius_Alternator * kAngle_Alternator
  du_Alternator: double [m/s] = kRadius_Alternator * kRate_Alternator
  u_Idler: double [m] = kRadius_Idler * kAngle_Idler
  du_Idler: double [m/s] = kRadius_Idler * kRate_Idler
  u_AC: double [m] = kRadius_AC * kAngle_AC
  du_AC: double [m/s] = kRadius_AC * kRate_AC
  stretch_Crank__WaterPump: double [m] = u_WaterPump - u_Crank
  stretchRate_Crank__WaterPump: double [m/s] = du_WaterPump - du_Crank
  tension_Crank__WaterPump: double [N] = SpanTension(kParameters_Crank__WaterPump, stretch_Crank__WaterPump, stretchRate_Crank__WaterPump)
  stretch_WaterPump__Alternator: double [m] = u_Alternator - u_WaterPump
  stretchRate_WaterPump__Alternator: double [m/s] = du_Alternator - du_WaterPump
  tension_WaterPump__Alternator: double [N] = SpanTension(kParameters_WaterPump__Alternator, stretch_WaterPump__Alternator, stretchRate_WaterPump__Alternator)
  stretch_Alternator__Idler: double [m] = u_Idler - u_Alternator
  stretchRate_Alternator__Idler: double [m/s] = du_Idler - du_Alternator
  tension_Alternator__Idler: double [N] = SpanTension(kParameters_Alternator__Idler, stretch_Alternator__Idler, stretchRate_Alternator__Idler)
  stretch_Idler__AC: double [m] = u_AC - u_Idler
  stretchRate_Idler__AC: double [m/s] = du_AC - du_Idler
  tension_Idler__AC: double [N] = SpanTension(kParameters_Idler__AC, stretch_Idler__AC, stretchRate_Idler__AC)
  stretch_AC__Crank: double [m] = u_Crank - u_AC
  stretchRate_AC__Crank: double [m/s] = du_Crank - du_AC
  tension_AC__Crank: double [N] = SpanTension(kParameters_AC__Crank, stretch_AC__Crank, stretchRate_AC__Crank)
  relativeAngle_OAP: double [rad] = kAngle_Alternator - kAngle_AlternatorRotor
  relativeRate_OAP: double [rad/s] = kRate_Alternator - kRate_AlternatorRotor
  windUp_OAP: double [rad] = ClutchWindUp(relativeAngle_OAP, clutchOffset_OAP)
  torque_OAP: double [N*m] = ClutchHeld(clutchMode_OAP) ? ClutchHeldTorque(kInertia_Alternator, BeltTorque(kRadius_Alternator, SpanForce(mode_Alternator__Idler, tension_Alternator__Idler), -1, SpanForce(mode_WaterPump__Alternator, tension_WaterPump__Alternator), 1) - (static_ ? kLoad_Alternator.mean() : kLoad_Alternator.at(t, nominalSpeed_Alternator * t + kAngle_Alternator)), kInertia_AlternatorRotor, 0 - kLoad_AlternatorRotor.atSpeed(nominalSpeed_Alternator + kRate_AlternatorRotor)) : ClutchTorque(kClutch_OAP, clutchMode_OAP, windUp_OAP, relativeRate_OAP)

rhs
  compute the kinematics
  d/dt kAngle_WaterPump = kRate_WaterPump
  d/dt kRate_WaterPump = CoordinateAcceleration(kInertia_WaterPump, BeltTorque(kRadius_WaterPump, SpanForce(mode_WaterPump__Alternator, tension_WaterPump__Alternator), -1, SpanForce(mode_Crank__WaterPump, tension_Crank__WaterPump), 1), static_ ? kLoad_WaterPump.mean() : kLoad_WaterPump.at(t, nominalSpeed_WaterPump * t + kAngle_WaterPump))
  d/dt kAngle_Alternator = kRate_Alternator
  d/dt kRate_Alternator = CoordinateAcceleration(kInertia_Alternator, BeltTorque(kRadius_Alternator, SpanForce(mode_Alternator__Idler, tension_Alternator__Idler), -1, SpanForce(mode_WaterPump__Alternator, tension_WaterPump__Alternator), 1) - torque_OAP, static_ ? kLoad_Alternator.mean() : kLoad_Alternator.at(t, nominalSpeed_Alternator * t + kAngle_Alternator))
  d/dt kAngle_Idler = kRate_Idler
  d/dt kRate_Idler = CoordinateAcceleration(kInertia_Idler, BeltTorque(kRadius_Idler, SpanForce(mode_Idler__AC, tension_Idler__AC), -1, SpanForce(mode_Alternator__Idler, tension_Alternator__Idler), 1), static_ ? kLoad_Idler.mean() : kLoad_Idler.at(t, nominalSpeed_Idler * t + kAngle_Idler))
  d/dt kAngle_AC = kRate_AC
  d/dt kRate_AC = CoordinateAcceleration(kInertia_AC, BeltTorque(kRadius_AC, SpanForce(mode_AC__Crank, tension_AC__Crank), -1, SpanForce(mode_Idler__AC, tension_Idler__AC), 1), static_ ? kLoad_AC.mean() : kLoad_AC.at(t, nominalSpeed_AC * t + kAngle_AC))
  d/dt kAngle_AlternatorRotor = kRate_AlternatorRotor
  d/dt kRate_AlternatorRotor = CoordinateAcceleration(kInertia_AlternatorRotor, 0 + torque_OAP, kLoad_AlternatorRotor.atSpeed(nominalSpeed_Alternator + kRate_AlternatorRotor))

guards
  kGuard_Crank__WaterPump = SpanGuard(mode_Crank__WaterPump, tension_Crank__WaterPump)
    label SpanGuardName("Crank->WaterPump", mode_Crank__WaterPump)
    on switch: mode_Crank__WaterPump = OtherSpanMode(mode_Crank__WaterPump)
  kGuard_WaterPump__Alternator = SpanGuard(mode_WaterPump__Alternator, tension_WaterPump__Alternator)
    label SpanGuardName("WaterPump->Alternator", mode_WaterPump__Alternator)
    on switch: mode_WaterPump__Alternator = OtherSpanMode(mode_WaterPump__Alternator)
  kGuard_Alternator__Idler = SpanGuard(mode_Alternator__Idler, tension_Alternator__Idler)
    label SpanGuardName("Alternator->Idler", mode_Alternator__Idler)
    on switch: mode_Alternator__Idler = OtherSpanMode(mode_Alternator__Idler)
  kGuard_Idler__AC = SpanGuard(mode_Idler__AC, tension_Idler__AC)
    label SpanGuardName("Idler->AC", mode_Idler__AC)
    on switch: mode_Idler__AC = OtherSpanMode(mode_Idler__AC)
  kGuard_AC__Crank = SpanGuard(mode_AC__Crank, tension_AC__Crank)
    label SpanGuardName("AC->Crank", mode_AC__Crank)
    on switch: mode_AC__Crank = OtherSpanMode(mode_AC__Crank)
  kGuard_OAP_Clutch0 = ClutchGuard(clutchMode_OAP, windUp_OAP, relativeRate_OAP, torque_OAP)
    label ClutchGuardName("OAP", clutchMode_OAP, 0)
    on switch: compute the kinematics
    on switch: held_OAP: double [N*m] = ClutchHeldTorque(kInertia_Alternator, BeltTorque(kRadius_Alternator, SpanForce(mode_Alternator__Idler, tension_Alternator__Idler), -1, SpanForce(mode_WaterPump__Alternator, tension_WaterPump__Alternator), 1) - (static_ ? kLoad_Alternator.mean() : kLoad_Alternator.at(t, nominalSpeed_Alternator * t + kAngle_Alternator)), kInertia_AlternatorRotor, 0 - kLoad_AlternatorRotor.atSpeed(nominalSpeed_Alternator + kRate_AlternatorRotor))
    on switch: kRate_AlternatorRotor = ClutchDrivenRateAfterSwitch(clutchMode_OAP, kRate_Alternator, kRate_AlternatorRotor)
    on switch: clutchMode_OAP = ClutchModeAfterSwitch(kClutch_OAP, clutchMode_OAP, 0, held_OAP)
    on switch: clutchOffset_OAP = ClutchOffsetAfterSwitch(clutchMode_OAP, relativeAngle_OAP, clutchOffset_OAP)
  kGuard_OAP_Clutch1 = ClutchOverrunGuard(kClutch_OAP, clutchMode_OAP, torque_OAP)
    label ClutchGuardName("OAP", clutchMode_OAP, 1)
    on switch: compute the kinematics
    on switch: held_OAP: double [N*m] = ClutchHeldTorque(kInertia_Alternator, BeltTorque(kRadius_Alternator, SpanForce(mode_Alternator__Idler, tension_Alternator__Idler), -1, SpanForce(mode_WaterPump__Alternator, tension_WaterPump__Alternator), 1) - (static_ ? kLoad_Alternator.mean() : kLoad_Alternator.at(t, nominalSpeed_Alternator * t + kAngle_Alternator)), kInertia_AlternatorRotor, 0 - kLoad_AlternatorRotor.atSpeed(nominalSpeed_Alternator + kRate_AlternatorRotor))
    on switch: kRate_AlternatorRotor = ClutchDrivenRateAfterSwitch(clutchMode_OAP, kRate_Alternator, kRate_AlternatorRotor)
    on switch: clutchMode_OAP = ClutchModeAfterSwitch(kClutch_OAP, clutchMode_OAP, 1, held_OAP)
    on switch: clutchOffset_OAP = ClutchOffsetAfterSwitch(clutchMode_OAP, relativeAngle_OAP, clutchOffset_OAP)

after the switches

reset
  compute the kinematics
  mode_Crank__WaterPump = SpanModeOf(tension_Crank__WaterPump)
  mode_WaterPump__Alternator = SpanModeOf(tension_WaterPump__Alternator)
  mode_Alternator__Idler = SpanModeOf(tension_Alternator__Idler)
  mode_Idler__AC = SpanModeOf(tension_Idler__AC)
  mode_AC__Crank = SpanModeOf(tension_AC__Crank)
  clutchOffset_OAP = 0
  clutchMode_OAP = static_ ? Engaged : ClutchModeOf(relativeAngle_OAP, relativeRate_OAP)

outputs
  compute the kinematics
  out 0 Crank.angle [deg] = crankSpeed_ * t + crank.angle
  out 1 Crank.speed [rpm] = nominalSpeed_Crank + crank.rate
  out 2 WaterPump.speed [rpm] = nominalSpeed_WaterPump + kRate_WaterPump
  out 3 Alternator.speed [rpm] = nominalSpeed_Alternator + kRate_Alternator
  out 4 Idler.speed [rpm] = nominalSpeed_Idler + kRate_Idler
  out 5 AC.speed [rpm] = nominalSpeed_AC + kRate_AC
  out 6 AlternatorRotor.speed [rpm] = nominalSpeed_Alternator + kRate_AlternatorRotor
  out 7 Crank->WaterPump.force [N] = SpanForce(mode_Crank__WaterPump, tension_Crank__WaterPump)
  out 8 WaterPump->Alternator.force [N] = SpanForce(mode_WaterPump__Alternator, tension_WaterPump__Alternator)
  out 9 Alternator->Idler.force [N] = SpanForce(mode_Alternator__Idler, tension_Alternator__Idler)
  out 10 Idler->AC.force [N] = SpanForce(mode_Idler__AC, tension_Idler__AC)
  out 11 AC->Crank.force [N] = SpanForce(mode_AC__Crank, tension_AC__Crank)
  out 12 Crank.hub_load [N] = HubLoad(SpanForce(mode_AC__Crank, tension_AC__Crank), kDirectionX_AC__Crank, kDirectionY_AC__Crank, SpanForce(mode_Crank__WaterPump, tension_Crank__WaterPump), kDirectionX_Crank__WaterPump, kDirectionY_Crank__WaterPump, centrifugal_)
  out 13 Crank.hub_load_direction [deg] = HubLoadDirection(SpanForce(mode_AC__Crank, tension_AC__Crank), kDirectionX_AC__Crank, kDirectionY_AC__Crank, SpanForce(mode_Crank__WaterPump, tension_Crank__WaterPump), kDirectionX_Crank__WaterPump, kDirectionY_Crank__WaterPump, centrifugal_, kHubDirection_Crank)
  out 14 Crank.slip_margin [1] = SlipMargin(SpanForce(mode_AC__Crank, tension_AC__Crank), SpanForce(mode_Crank__WaterPump, tension_Crank__WaterPump), centrifugal_, 0.8, CurrentWrap(kDirectionX_AC__Crank, kDirectionY_AC__Crank, kDirectionX_Crank__WaterPump, kDirectionY_Crank__WaterPump, -1, 1.4866328382047822))
  out 15 WaterPump.hub_load [N] = HubLoad(SpanForce(mode_Crank__WaterPump, tension_Crank__WaterPump), kDirectionX_Crank__WaterPump, kDirectionY_Crank__WaterPump, SpanForce(mode_WaterPump__Alternator, tension_WaterPump__Alternator), kDirectionX_WaterPump__Alternator, kDirectionY_WaterPump__Alternator, centrifugal_)
  out 16 WaterPump.hub_load_direction [deg] = HubLoadDirection(SpanForce(mode_Crank__WaterPump, tension_Crank__WaterPump), kDirectionX_Crank__WaterPump, kDirectionY_Crank__WaterPump, SpanForce(mode_WaterPump__Alternator, tension_WaterPump__Alternator), kDirectionX_WaterPump__Alternator, kDirectionY_WaterPump__Alternator, centrifugal_, kHubDirection_WaterPump)
  out 17 WaterPump.slip_margin [1] = SlipMargin(SpanForce(mode_Crank__WaterPump, tension_Crank__WaterPump), SpanForce(mode_WaterPump__Alternator, tension_WaterPump__Alternator), centrifugal_, 0.8, CurrentWrap(kDirectionX_Crank__WaterPump, kDirectionY_Crank__WaterPump, kDirectionX_WaterPump__Alternator, kDirectionY_WaterPump__Alternator, -1, 0.9162822191234511))
  out 18 Alternator.hub_load [N] = HubLoad(SpanForce(mode_WaterPump__Alternator, tension_WaterPump__Alternator), kDirectionX_WaterPump__Alternator, kDirectionY_WaterPump__Alternator, SpanForce(mode_Alternator__Idler, tension_Alternator__Idler), kDirectionX_Alternator__Idler, kDirectionY_Alternator__Idler, centrifugal_)
  out 19 Alternator.hub_load_direction [deg] = HubLoadDirection(SpanForce(mode_WaterPump__Alternator, tension_WaterPump__Alternator), kDirectionX_WaterPump__Alternator, kDirectionY_WaterPump__Alternator, SpanForce(mode_Alternator__Idler, tension_Alternator__Idler), kDirectionX_Alternator__Idler, kDirectionY_Alternator__Idler, centrifugal_, kHubDirection_Alternator)
  out 20 Alternator.slip_margin [1] = SlipMargin(SpanForce(mode_WaterPump__Alternator, tension_WaterPump__Alternator), SpanForce(mode_Alternator__Idler, tension_Alternator__Idler), centrifugal_, 0.8, CurrentWrap(kDirectionX_WaterPump__Alternator, kDirectionY_WaterPump__Alternator, kDirectionX_Alternator__Idler, kDirectionY_Alternator__Idler, -1, 1.988040433207027))
  out 21 Idler.hub_load [N] = HubLoad(SpanForce(mode_Alternator__Idler, tension_Alternator__Idler), kDirectionX_Alternator__Idler, kDirectionY_Alternator__Idler, SpanForce(mode_Idler__AC, tension_Idler__AC), kDirectionX_Idler__AC, kDirectionY_Idler__AC, centrifugal_)
  out 22 Idler.hub_load_direction [deg] = HubLoadDirection(SpanForce(mode_Alternator__Idler, tension_Alternator__Idler), kDirectionX_Alternator__Idler, kDirectionY_Alternator__Idler, SpanForce(mode_Idler__AC, tension_Idler__AC), kDirectionX_Idler__AC, kDirectionY_Idler__AC, centrifugal_, kHubDirection_Idler)
  out 23 Idler.slip_margin [1] = SlipMargin(SpanForce(mode_Alternator__Idler, tension_Alternator__Idler), SpanForce(mode_Idler__AC, tension_Idler__AC), centrifugal_, 0.273616114660535, CurrentWrap(kDirectionX_Alternator__Idler, kDirectionY_Alternator__Idler, kDirectionX_Idler__AC, kDirectionY_Idler__AC, 1, 0.445066492147822))
  out 24 AC.hub_load [N] = HubLoad(SpanForce(mode_Idler__AC, tension_Idler__AC), kDirectionX_Idler__AC, kDirectionY_Idler__AC, SpanForce(mode_AC__Crank, tension_AC__Crank), kDirectionX_AC__Crank, kDirectionY_AC__Crank, centrifugal_)
  out 25 AC.hub_load_direction [deg] = HubLoadDirection(SpanForce(mode_Idler__AC, tension_Idler__AC), kDirectionX_Idler__AC, kDirectionY_Idler__AC, SpanForce(mode_AC__Crank, tension_AC__Crank), kDirectionX_AC__Crank, kDirectionY_AC__Crank, centrifugal_, kHubDirection_AC)
  out 26 AC.slip_margin [1] = SlipMargin(SpanForce(mode_Idler__AC, tension_Idler__AC), SpanForce(mode_AC__Crank, tension_AC__Crank), centrifugal_, 0.8, CurrentWrap(kDirectionX_Idler__AC, kDirectionY_Idler__AC, kDirectionX_AC__Crank, kDirectionY_AC__Crank, -1, 2.3372963087921477))
  out 27 OAP.speed_difference [rpm] = relativeRate_OAP
  out 28 OAP.torque [N*m] = torque_OAP
  out 29 OAP.windup [deg] = EngagedWindUp(clutchMode_OAP, windUp_OAP)
  out 30 OAP.engaged [1] = EngagedFraction(clutchMode_OAP)

energy (returns e)
  compute the kinematics
  e: double [J] = 0
  e += 0.5 * kInertia_WaterPump * kRate_WaterPump * kRate_WaterPump
  e += 0.5 * kInertia_Alternator * kRate_Alternator * kRate_Alternator
  e += 0.5 * kInertia_Idler * kRate_Idler * kRate_Idler
  e += 0.5 * kInertia_AC * kRate_AC * kRate_AC
  e += SpanStrainEnergy(kParameters_Crank__WaterPump, stretch_Crank__WaterPump)
  e += SpanStrainEnergy(kParameters_WaterPump__Alternator, stretch_WaterPump__Alternator)
  e += SpanStrainEnergy(kParameters_Alternator__Idler, stretch_Alternator__Idler)
  e += SpanStrainEnergy(kParameters_Idler__AC, stretch_Idler__AC)
  e += SpanStrainEnergy(kParameters_AC__Crank, stretch_AC__Crank)
  e += 0.5 * kInertia_AlternatorRotor * kRate_AlternatorRotor * kRate_AlternatorRotor
  e += ClutchEnergy(kClutch_OAP, clutchMode_OAP, windUp_OAP)

dissipated power (returns p)
  compute the kinematics
  p: double [W] = 0
  p += SpanDissipation(kParameters_Crank__WaterPump, mode_Crank__WaterPump, stretch_Crank__WaterPump, stretchRate_Crank__WaterPump)
  p += SpanDissipation(kParameters_WaterPump__Alternator, mode_WaterPump__Alternator, stretch_WaterPump__Alternator, stretchRate_WaterPump__Alternator)
  p += SpanDissipation(kParameters_Alternator__Idler, mode_Alternator__Idler, stretch_Alternator__Idler, stretchRate_Alternator__Idler)
  p += SpanDissipation(kParameters_Idler__AC, mode_Idler__AC, stretch_Idler__AC, stretchRate_Idler__AC)
  p += SpanDissipation(kParameters_AC__Crank, mode_AC__Crank, stretch_AC__Crank, stretchRate_AC__Crank)
  p += ClutchDissipation(kClutch_OAP, clutchMode_OAP, relativeRate_OAP)

infeasibility
