equations of drive ReferenceSlip (23 states, 8 coordinates, 28 guards, 73 outputs)

slots (storage, type, unit, what)
  time t: double, s: time
  parameter crankSpeed_: double, rad/s: the analysis' engine speed
  parameter static_: bool: static equilibrium: crank frozen at its t = 0 position, loads at their mean, no friction on the arms, no stops
  mode halt_: std::string: set by a contact, clearance or lift-off guard: the run ends there
  state kAngle_TensionerPulley [0]: double, rad: TensionerPulley rotation deviation
  state kRate_TensionerPulley [8]: double, rad/s: TensionerPulley rotation rate
  state kAngle_WaterPump [1]: double, rad: WaterPump rotation deviation
  state kRate_WaterPump [9]: double, rad/s: WaterPump rotation rate
  state kAngle_Alternator [2]: double, rad: Alternator rotation deviation
  state kRate_Alternator [10]: double, rad/s: Alternator rotation rate
  state kAngle_Idler [3]: double, rad: Idler rotation deviation
  state kRate_Idler [11]: double, rad/s: Idler rotation rate
  state kAngle_SteeringPump [4]: double, rad: SteeringPump rotation deviation
  state kRate_SteeringPump [12]: double, rad/s: SteeringPump rotation rate
  state kAngle_AC [5]: double, rad: AC rotation deviation
  state kRate_AC [13]: double, rad/s: AC rotation rate
  state kArmAngle_Tensioner [6]: double, rad: Tensioner arm angle deviation
  state kArmRate_Tensioner [14]: double, rad/s: Tensioner arm angle rate
  state kAngle_AlternatorRotor [7]: double, rad: AlternatorRotor rotation deviation
  state kRate_AlternatorRotor [15]: double, rad/s: AlternatorRotor rotation rate
  state kSlip_Crank [16]: double, m: the belt's slip on Crank, ahead of its surface
  state kSlip_TensionerPulley [17]: double, m: the belt's slip on TensionerPulley, ahead of its surface
  state kSlip_WaterPump [18]: double, m: the belt's slip on WaterPump, ahead of its surface
  state kSlip_Alternator [19]: double, m: the belt's slip on Alternator, ahead of its surface
  state kSlip_Idler [20]: double, m: the belt's slip on Idler, ahead of its surface
  state kSlip_SteeringPump [21]: double, m: the belt's slip on SteeringPump, ahead of its surface
  state kSlip_AC [22]: double, m: the belt's slip on AC, ahead of its surface
  mode mode_Crank__TensionerPulley: SpanMode: taut or slack
  mode mode_TensionerPulley__WaterPump: SpanMode: taut or slack
  mode mode_WaterPump__Alternator: SpanMode: taut or slack
  mode mode_Alternator__Idler: SpanMode: taut or slack
  mode mode_Idler__SteeringPump: SpanMode: taut or slack
  mode mode_SteeringPump__AC: SpanMode: taut or slack
  mode mode_AC__Crank: SpanMode: taut or slack
  mode armMode_Tensioner: ArmMode: stuck or sliding
  mode stopMode_Tensioner: StopMode: free or at a stop
  mode clutchMode_OAP: ClutchMode: engaged, free-wheeling or held by its drag
  mode clutchOffset_OAP: double, rad: the relative rotation at which it engaged: the wind-up is counted from it
  mode slipMode_Crank: SlipMode: the belt on Crank: stuck, or sliding ahead or behind
  mode slipMode_TensionerPulley: SlipMode: the belt on TensionerPulley: stuck, or sliding ahead or behind
  mode slipMode_WaterPump: SlipMode: the belt on WaterPump: stuck, or sliding ahead or behind
  mode slipMode_Alternator: SlipMode: the belt on Alternator: stuck, or sliding ahead or behind
  mode slipMode_Idler: SlipMode: the belt on Idler: stuck, or sliding ahead or behind
  mode slipMode_SteeringPump: SlipMode: the belt on SteeringPump: stuck, or sliding ahead or behind
  mode slipMode_AC: SlipMode: the belt on AC: stuck, or sliding ahead or behind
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
  kSourcePositions: list of SourcePosition = [MakeSourcePosition("belt PK6", 15, 8), MakeSourcePosition("pulley Crank", 9, 10), MakeSourcePosition("tensioner Tensioner", 8, 13), MakeSourcePosition("pulley TensionerPulley", 11, 10), MakeSourcePosition("pulley WaterPump", 7, 10), MakeSourcePosition("pulley Alternator", 6, 10), MakeSourcePosition("rotor AlternatorRotor", 5, 9), MakeSourcePosition("clutch OAP", 6, 10), MakeSourcePosition("pulley Idler", 8, 10), MakeSourcePosition("pulley SteeringPump", 7, 10), MakeSourcePosition("pulley AC", 6, 10), MakeSourcePosition("excitation CrankMotion", 12, 14), MakeSourcePosition("analysis Idle", 27, 12)]
  kSources: SourceTable = MakeSourceTable("reference-slip.belt", kSourcePositions)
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
  kInertia_Alternator: double [kg*m^2] = 1e-04
  kLoad_Alternator: LoadTorque [N*m] = MakeLoadTorque(None, 0, [], [])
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
  kLoadKeys_AC: list of double [s] = [0, 0.3, 0.32]
  kLoadValues_AC: list of double [N*m] = [5, 5, 60]
  kLoad_AC: LoadTorque [N*m] = MakeLoadTorque(OverTime, 0, kLoadKeys_AC, kLoadValues_AC)
  kSlipFriction_Crank: double = 0.8
  kSlipFriction_TensionerPulley: double = 0.273616114660535
  kSlipFriction_WaterPump: double = 0.8
  kSlipFriction_Alternator: double = 0.8
  kCapstan_Alternator: double = 4.905869505713598
  kSlipFriction_Idler: double = 0.273616114660535
  kCapstan_Idler: double = 1.5239656798195975
  kSlipFriction_SteeringPump: double = 0.8
  kCapstan_SteeringPump: double = 4.218704561149889
  kSlipFriction_AC: double = 0.8
  kCapstan_AC: double = 3.691751990294718
  kPivot_Tensioner: Point [m] = MakePoint(-0.05, 0.2)
  kArmLength_Tensioner: double [m] = 0.08
  kNominalAngle_Tensioner: double [rad] = -1.5707963267948966
  kNominalDirection_Tensioner: Direction = MakeDirection(6.123233995736766e-17, -1)
  kInertia_Tensioner: double [kg*m^2] = 0.00111
  kIntoBelt_Tensioner: int = 1
  kSpringTorque_Tensioner: double [N*m] = 36
  kSpringRate_Tensioner: double [N*m/rad] = 25
  kFriction_Tensioner: Friction = MakeFriction(3, 3)
  kStops_Tensioner: StopParameters = MakeStops(-2.0943951023931953, -1.0471975511965976, 10000, 300)
  kInertia_AlternatorRotor: double [kg*m^2] = 0.0027
  kLoad_AlternatorRotor: LoadTorque [N*m] = MakeLoadTorque(Constant, 3, [], [])
  kClutch_OAP: ClutchParameters = MakeClutch(2000, 1.5, 0.002, 0.05)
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
  u_Crank: double [m] = kRadius_Crank * crank.angle + kSlip_Crank
  du_Crank: double [m/s] = kRadius_Crank * crank.rate
  u_TensionerPulley: double [m] = kRadius_TensionerPulley * kAngle_TensionerPulley + kSlip_TensionerPulley
  du_TensionerPulley: double [m/s] = kRadius_TensionerPulley * kRate_TensionerPulley
  u_WaterPump: double [m] = kRadius_WaterPump * kAngle_WaterPump + kSlip_WaterPump
  du_WaterPump: double [m/s] = kRadius_WaterPump * kRate_WaterPump
  u_Alternator: double [m] = kRadius_Alternator * kAngle_Alternator + kSlip_Alternator
  du_Alternator: double [m/s] = kRadius_Alternator * kRate_Alternator
  u_Idler: double [m] = kRadius_Idler * kAngle_Idler + kSlip_Idler
  du_Idler: double [m/s] = kRadius_Idler * kRate_Idler
  u_SteeringPump: double [m] = kRadius_SteeringPump * kAngle_SteeringPump + kSlip_SteeringPump
  du_SteeringPump: double [m/s] = kRadius_SteeringPump * kRate_SteeringPump
  u_AC: double [m] = kRadius_AC * kAngle_AC + kSlip_AC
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
  slipRing: list of SlipLink = [MakeSlipLink(slipMode_Crank, Slips(slipMode_Crank) ? CapstanLimit(kSlipFriction_Crank, CurrentWrap(kDirectionX_AC__Crank, kDirectionY_AC__Crank, partials_Crank__TensionerPulley.unit.x, partials_Crank__TensionerPulley.unit.y, -1, 2.5174241072007133)) : 1, tension_Crank__TensionerPulley, mode_Crank__TensionerPulley, kParameters_Crank__TensionerPulley.dampingPerLength), MakeSlipLink(slipMode_TensionerPulley, Slips(slipMode_TensionerPulley) ? CapstanLimit(kSlipFriction_TensionerPulley, CurrentWrap(partials_Crank__TensionerPulley.unit.x, partials_Crank__TensionerPulley.unit.y, partials_TensionerPulley__WaterPump.unit.x, partials_TensionerPulley__WaterPump.unit.y, 1, 1.7099206681697834)) : 1, tension_TensionerPulley__WaterPump, mode_TensionerPulley__WaterPump, kParameters_TensionerPulley__WaterPump.dampingPerLength), MakeSlipLink(slipMode_WaterPump, Slips(slipMode_WaterPump) ? CapstanLimit(kSlipFriction_WaterPump, CurrentWrap(partials_TensionerPulley__WaterPump.unit.x, partials_TensionerPulley__WaterPump.unit.y, kDirectionX_WaterPump__Alternator, kDirectionY_WaterPump__Alternator, -1, 1.595411618297304)) : 1, tension_WaterPump__Alternator, mode_WaterPump__Alternator, kParameters_WaterPump__Alternator.dampingPerLength), MakeSlipLink(slipMode_Alternator, kCapstan_Alternator, tension_Alternator__Idler, mode_Alternator__Idler, kParameters_Alternator__Idler.dampingPerLength), MakeSlipLink(slipMode_Idler, kCapstan_Idler, tension_Idler__SteeringPump, mode_Idler__SteeringPump, kParameters_Idler__SteeringPump.dampingPerLength), MakeSlipLink(slipMode_SteeringPump, kCapstan_SteeringPump, tension_SteeringPump__AC, mode_SteeringPump__AC, kParameters_SteeringPump__AC.dampingPerLength), MakeSlipLink(slipMode_AC, kCapstan_AC, tension_AC__Crank, mode_AC__Crank, kParameters_AC__Crank.dampingPerLength)]
  slipRate_Crank: double [m/s] = static_ ? 0 : SlipRate(slipRing, centrifugal_, 0)
  slipRate_TensionerPulley: double [m/s] = static_ ? 0 : SlipRate(slipRing, centrifugal_, 1)
  slipRate_WaterPump: double [m/s] = static_ ? 0 : SlipRate(slipRing, centrifugal_, 2)
  slipRate_Alternator: double [m/s] = static_ ? 0 : SlipRate(slipRing, centrifugal_, 3)
  slipRate_Idler: double [m/s] = static_ ? 0 : SlipRate(slipRing, centrifugal_, 4)
  slipRate_SteeringPump: double [m/s] = static_ ? 0 : SlipRate(slipRing, centrifugal_, 5)
  slipRate_AC: double [m/s] = static_ ? 0 : SlipRate(slipRing, centrifugal_, 6)
  slippingStretchRate_Crank__TensionerPulley: double [m/s] = stretchRate_Crank__TensionerPulley + slipRate_TensionerPulley - slipRate_Crank
  slippingTension_Crank__TensionerPulley: double [N] = SpanTension(kParameters_Crank__TensionerPulley, stretch_Crank__TensionerPulley, slippingStretchRate_Crank__TensionerPulley)
  slippingStretchRate_TensionerPulley__WaterPump: double [m/s] = stretchRate_TensionerPulley__WaterPump + slipRate_WaterPump - slipRate_TensionerPulley
  slippingTension_TensionerPulley__WaterPump: double [N] = SpanTension(kParameters_TensionerPulley__WaterPump, stretch_TensionerPulley__WaterPump, slippingStretchRate_TensionerPulley__WaterPump)
  slippingStretchRate_WaterPump__Alternator: double [m/s] = stretchRate_WaterPump__Alternator + slipRate_Alternator - slipRate_WaterPump
  slippingTension_WaterPump__Alternator: double [N] = SpanTension(kParameters_WaterPump__Alternator, stretch_WaterPump__Alternator, slippingStretchRate_WaterPump__Alternator)
  slippingStretchRate_Alternator__Idler: double [m/s] = stretchRate_Alternator__Idler + slipRate_Idler - slipRate_Alternator
  slippingTension_Alternator__Idler: double [N] = SpanTension(kParameters_Alternator__Idler, stretch_Alternator__Idler, slippingStretchRate_Alternator__Idler)
  slippingStretchRate_Idler__SteeringPump: double [m/s] = stretchRate_Idler__SteeringPump + slipRate_SteeringPump - slipRate_Idler
  slippingTension_Idler__SteeringPump: double [N] = SpanTension(kParameters_Idler__SteeringPump, stretch_Idler__SteeringPump, slippingStretchRate_Idler__SteeringPump)
  slippingStretchRate_SteeringPump__AC: double [m/s] = stretchRate_SteeringPump__AC + slipRate_AC - slipRate_SteeringPump
  slippingTension_SteeringPump__AC: double [N] = SpanTension(kParameters_SteeringPump__AC, stretch_SteeringPump__AC, slippingStretchRate_SteeringPump__AC)
  slippingStretchRate_AC__Crank: double [m/s] = stretchRate_AC__Crank + slipRate_Crank - slipRate_AC
  slippingTension_AC__Crank: double [N] = SpanTension(kParameters_AC__Crank, stretch_AC__Crank, slippingStretchRate_AC__Crank)
  belt_Tensioner: double [N*m] = ArmBeltTorque(position_Tensioner.perAngle, HubShare(SpanForce(mode_TensionerPulley__WaterPump, slippingTension_TensionerPulley__WaterPump), centrifugal_), partials_TensionerPulley__WaterPump.byLeavingCenter, HubShare(SpanForce(mode_Crank__TensionerPulley, slippingTension_Crank__TensionerPulley), centrifugal_), partials_Crank__TensionerPulley.byArrivingCenter)
  stop_Tensioner: double [N*m] = static_ ? 0 : StopTorque(kStops_Tensioner, stopMode_Tensioner, angle_Tensioner, rate_Tensioner)
  spring_Tensioner: double [N*m] = SpringTorque(kSpringTorque_Tensioner, kSpringRate_Tensioner, kIntoBelt_Tensioner, angle_Tensioner, kNominalAngle_Tensioner)
  other_Tensioner: double [N*m] = ArmOtherTorque(belt_Tensioner, spring_Tensioner, stop_Tensioner)
  relativeAngle_OAP: double [rad] = kAngle_Alternator - kAngle_AlternatorRotor
  relativeRate_OAP: double [rad/s] = kRate_Alternator - kRate_AlternatorRotor
  windUp_OAP: double [rad] = ClutchWindUp(relativeAngle_OAP, clutchOffset_OAP)
  torque_OAP: double [N*m] = ClutchHeld(clutchMode_OAP) ? ClutchHeldTorque(kInertia_Alternator, BeltTorque(kRadius_Alternator, SpanForce(mode_Alternator__Idler, slippingTension_Alternator__Idler), -1, SpanForce(mode_WaterPump__Alternator, slippingTension_WaterPump__Alternator), 1) - (static_ ? kLoad_Alternator.mean() : kLoad_Alternator.at(t, nominalSpeed_Alternator * t + kAngle_Alternator)), kInertia_AlternatorRotor, 0 - (static_ ? kLoad_AlternatorRotor.mean() : kLoad_AlternatorRotor.at(t, nominalSpeed_Alternator * t + kAngle_AlternatorRotor))) : ClutchTorque(kClutch_OAP, clutchMode_OAP, windUp_OAP, relativeRate_OAP)

rhs
  compute the kinematics
  d/dt kAngle_TensionerPulley = kRate_TensionerPulley
  d/dt kRate_TensionerPulley = CoordinateAcceleration(kInertia_TensionerPulley, BeltTorque(kRadius_TensionerPulley, SpanForce(mode_TensionerPulley__WaterPump, slippingTension_TensionerPulley__WaterPump), -1, SpanForce(mode_Crank__TensionerPulley, slippingTension_Crank__TensionerPulley), 1), static_ ? kLoad_TensionerPulley.mean() : kLoad_TensionerPulley.at(t, nominalSpeed_TensionerPulley * t + kAngle_TensionerPulley))
  d/dt kAngle_WaterPump = kRate_WaterPump
  d/dt kRate_WaterPump = CoordinateAcceleration(kInertia_WaterPump, BeltTorque(kRadius_WaterPump, SpanForce(mode_WaterPump__Alternator, slippingTension_WaterPump__Alternator), -1, SpanForce(mode_TensionerPulley__WaterPump, slippingTension_TensionerPulley__WaterPump), 1), static_ ? kLoad_WaterPump.mean() : kLoad_WaterPump.at(t, nominalSpeed_WaterPump * t + kAngle_WaterPump))
  d/dt kAngle_Alternator = kRate_Alternator
  d/dt kRate_Alternator = CoordinateAcceleration(kInertia_Alternator, BeltTorque(kRadius_Alternator, SpanForce(mode_Alternator__Idler, slippingTension_Alternator__Idler), -1, SpanForce(mode_WaterPump__Alternator, slippingTension_WaterPump__Alternator), 1) - torque_OAP, static_ ? kLoad_Alternator.mean() : kLoad_Alternator.at(t, nominalSpeed_Alternator * t + kAngle_Alternator))
  d/dt kAngle_Idler = kRate_Idler
  d/dt kRate_Idler = CoordinateAcceleration(kInertia_Idler, BeltTorque(kRadius_Idler, SpanForce(mode_Idler__SteeringPump, slippingTension_Idler__SteeringPump), -1, SpanForce(mode_Alternator__Idler, slippingTension_Alternator__Idler), 1), static_ ? kLoad_Idler.mean() : kLoad_Idler.at(t, nominalSpeed_Idler * t + kAngle_Idler))
  d/dt kAngle_SteeringPump = kRate_SteeringPump
  d/dt kRate_SteeringPump = CoordinateAcceleration(kInertia_SteeringPump, BeltTorque(kRadius_SteeringPump, SpanForce(mode_SteeringPump__AC, slippingTension_SteeringPump__AC), -1, SpanForce(mode_Idler__SteeringPump, slippingTension_Idler__SteeringPump), 1), static_ ? kLoad_SteeringPump.mean() : kLoad_SteeringPump.at(t, nominalSpeed_SteeringPump * t + kAngle_SteeringPump))
  d/dt kAngle_AC = kRate_AC
  d/dt kRate_AC = CoordinateAcceleration(kInertia_AC, BeltTorque(kRadius_AC, SpanForce(mode_AC__Crank, slippingTension_AC__Crank), -1, SpanForce(mode_SteeringPump__AC, slippingTension_SteeringPump__AC), 1), static_ ? kLoad_AC.mean() : kLoad_AC.at(t, nominalSpeed_AC * t + kAngle_AC))
  d/dt kArmAngle_Tensioner = kArmRate_Tensioner
  d/dt kArmRate_Tensioner = static_ ? CoordinateAcceleration(kInertia_Tensioner, other_Tensioner, 0) : FrictionArmAcceleration(armMode_Tensioner, kInertia_Tensioner, other_Tensioner, FrictionTorque(kFriction_Tensioner, armMode_Tensioner, kIntoBelt_Tensioner, other_Tensioner))
  d/dt kAngle_AlternatorRotor = kRate_AlternatorRotor
  d/dt kRate_AlternatorRotor = CoordinateAcceleration(kInertia_AlternatorRotor, 0 + torque_OAP, static_ ? kLoad_AlternatorRotor.mean() : kLoad_AlternatorRotor.at(t, nominalSpeed_Alternator * t + kAngle_AlternatorRotor))
  d/dt kSlip_Crank = slipRate_Crank
  d/dt kSlip_TensionerPulley = slipRate_TensionerPulley
  d/dt kSlip_WaterPump = slipRate_WaterPump
  d/dt kSlip_Alternator = slipRate_Alternator
  d/dt kSlip_Idler = slipRate_Idler
  d/dt kSlip_SteeringPump = slipRate_SteeringPump
  d/dt kSlip_AC = slipRate_AC

guards
  kGuard_Crank__TensionerPulley = SpanGuard(mode_Crank__TensionerPulley, slippingTension_Crank__TensionerPulley)
    label SpanGuardName("Crank->TensionerPulley", mode_Crank__TensionerPulley)
    on switch: mode_Crank__TensionerPulley = OtherSpanMode(mode_Crank__TensionerPulley)
  kGuard_TensionerPulley__WaterPump = SpanGuard(mode_TensionerPulley__WaterPump, slippingTension_TensionerPulley__WaterPump)
    label SpanGuardName("TensionerPulley->WaterPump", mode_TensionerPulley__WaterPump)
    on switch: mode_TensionerPulley__WaterPump = OtherSpanMode(mode_TensionerPulley__WaterPump)
  kGuard_WaterPump__Alternator = SpanGuard(mode_WaterPump__Alternator, slippingTension_WaterPump__Alternator)
    label SpanGuardName("WaterPump->Alternator", mode_WaterPump__Alternator)
    on switch: mode_WaterPump__Alternator = OtherSpanMode(mode_WaterPump__Alternator)
  kGuard_Alternator__Idler = SpanGuard(mode_Alternator__Idler, slippingTension_Alternator__Idler)
    label SpanGuardName("Alternator->Idler", mode_Alternator__Idler)
    on switch: mode_Alternator__Idler = OtherSpanMode(mode_Alternator__Idler)
  kGuard_Idler__SteeringPump = SpanGuard(mode_Idler__SteeringPump, slippingTension_Idler__SteeringPump)
    label SpanGuardName("Idler->SteeringPump", mode_Idler__SteeringPump)
    on switch: mode_Idler__SteeringPump = OtherSpanMode(mode_Idler__SteeringPump)
  kGuard_SteeringPump__AC = SpanGuard(mode_SteeringPump__AC, slippingTension_SteeringPump__AC)
    label SpanGuardName("SteeringPump->AC", mode_SteeringPump__AC)
    on switch: mode_SteeringPump__AC = OtherSpanMode(mode_SteeringPump__AC)
  kGuard_AC__Crank = SpanGuard(mode_AC__Crank, slippingTension_AC__Crank)
    label SpanGuardName("AC->Crank", mode_AC__Crank)
    on switch: mode_AC__Crank = OtherSpanMode(mode_AC__Crank)
  kGuard_Tensioner_Friction0 = FrictionGuard(kFriction_Tensioner, armMode_Tensioner, 0, kIntoBelt_Tensioner, rate_Tensioner, other_Tensioner)
    label FrictionGuardName("Tensioner", armMode_Tensioner, 0)
    on switch: kArmRate_Tensioner = FrictionRateAfterSwitch(armMode_Tensioner, kArmRate_Tensioner)
    on switch: armMode_Tensioner = FrictionModeAfterSwitch(armMode_Tensioner, 0)
  kGuard_Tensioner_Friction1 = FrictionGuard(kFriction_Tensioner, armMode_Tensioner, 1, kIntoBelt_Tensioner, rate_Tensioner, other_Tensioner)
    label FrictionGuardName("Tensioner", armMode_Tensioner, 1)
    on switch: kArmRate_Tensioner = FrictionRateAfterSwitch(armMode_Tensioner, kArmRate_Tensioner)
    on switch: armMode_Tensioner = FrictionModeAfterSwitch(armMode_Tensioner, 1)
  kGuard_Tensioner_Stop0 = StopGuard(kStops_Tensioner, stopMode_Tensioner, 0, angle_Tensioner)
    label StopGuardName("Tensioner", stopMode_Tensioner, 0)
    on switch: stopMode_Tensioner = SwitchStop(stopMode_Tensioner, 0)
  kGuard_Tensioner_Stop1 = StopGuard(kStops_Tensioner, stopMode_Tensioner, 1, angle_Tensioner)
    label StopGuardName("Tensioner", stopMode_Tensioner, 1)
    on switch: stopMode_Tensioner = SwitchStop(stopMode_Tensioner, 1)
  kGuard_TensionerPulley_Touches_WaterPump = ContactGuard(position_Tensioner.center, kCenter_WaterPump, kRadius_TensionerPulley + kRadius_WaterPump)  (halts)
    label ContactGuardName("TensionerPulley", "WaterPump")
    on switch: halt_ = Located(kSources, 2, ContactMessage("Tensioner", "TensionerPulley", "WaterPump", kNominalAngle_Tensioner + kArmAngle_Tensioner, t))
  kGuard_OAP_Clutch0 = ClutchGuard(clutchMode_OAP, windUp_OAP, relativeRate_OAP, torque_OAP)
    label ClutchGuardName("OAP", clutchMode_OAP, 0)
    on switch: compute the kinematics
    on switch: held_OAP: double [N*m] = ClutchHeldTorque(kInertia_Alternator, BeltTorque(kRadius_Alternator, SpanForce(mode_Alternator__Idler, slippingTension_Alternator__Idler), -1, SpanForce(mode_WaterPump__Alternator, slippingTension_WaterPump__Alternator), 1) - (static_ ? kLoad_Alternator.mean() : kLoad_Alternator.at(t, nominalSpeed_Alternator * t + kAngle_Alternator)), kInertia_AlternatorRotor, 0 - (static_ ? kLoad_AlternatorRotor.mean() : kLoad_AlternatorRotor.at(t, nominalSpeed_Alternator * t + kAngle_AlternatorRotor)))
    on switch: kRate_AlternatorRotor = ClutchDrivenRateAfterSwitch(clutchMode_OAP, kRate_Alternator, kRate_AlternatorRotor)
    on switch: clutchMode_OAP = ClutchModeAfterSwitch(kClutch_OAP, clutchMode_OAP, 0, held_OAP)
    on switch: clutchOffset_OAP = ClutchOffsetAfterSwitch(clutchMode_OAP, relativeAngle_OAP, clutchOffset_OAP)
  kGuard_OAP_Clutch1 = ClutchOverrunGuard(kClutch_OAP, clutchMode_OAP, torque_OAP)
    label ClutchGuardName("OAP", clutchMode_OAP, 1)
    on switch: compute the kinematics
    on switch: held_OAP: double [N*m] = ClutchHeldTorque(kInertia_Alternator, BeltTorque(kRadius_Alternator, SpanForce(mode_Alternator__Idler, slippingTension_Alternator__Idler), -1, SpanForce(mode_WaterPump__Alternator, slippingTension_WaterPump__Alternator), 1) - (static_ ? kLoad_Alternator.mean() : kLoad_Alternator.at(t, nominalSpeed_Alternator * t + kAngle_Alternator)), kInertia_AlternatorRotor, 0 - (static_ ? kLoad_AlternatorRotor.mean() : kLoad_AlternatorRotor.at(t, nominalSpeed_Alternator * t + kAngle_AlternatorRotor)))
    on switch: kRate_AlternatorRotor = ClutchDrivenRateAfterSwitch(clutchMode_OAP, kRate_Alternator, kRate_AlternatorRotor)
    on switch: clutchMode_OAP = ClutchModeAfterSwitch(kClutch_OAP, clutchMode_OAP, 1, held_OAP)
    on switch: clutchOffset_OAP = ClutchOffsetAfterSwitch(clutchMode_OAP, relativeAngle_OAP, clutchOffset_OAP)
  kGuard_Crank_Slip = SlipGuard(slipMode_Crank, SpanForce(mode_AC__Crank, slippingTension_AC__Crank), SpanForce(mode_Crank__TensionerPulley, slippingTension_Crank__TensionerPulley), centrifugal_, CapstanLimit(kSlipFriction_Crank, CurrentWrap(kDirectionX_AC__Crank, kDirectionY_AC__Crank, partials_Crank__TensionerPulley.unit.x, partials_Crank__TensionerPulley.unit.y, -1, 2.5174241072007133)), slipRate_Crank)
    label SlipGuardName("Crank", slipMode_Crank)
    on switch: compute the kinematics
    on switch: slipMode_Crank = SlipModeAfterSwitch(slipMode_Crank, SpanForce(mode_AC__Crank, slippingTension_AC__Crank), SpanForce(mode_Crank__TensionerPulley, slippingTension_Crank__TensionerPulley), centrifugal_, CapstanLimit(kSlipFriction_Crank, CurrentWrap(kDirectionX_AC__Crank, kDirectionY_AC__Crank, partials_Crank__TensionerPulley.unit.x, partials_Crank__TensionerPulley.unit.y, -1, 2.5174241072007133)))
  kGuard_Crank_LiftsOff = SlipHaltGuard(slipRing, centrifugal_, 0, SpanForce(mode_AC__Crank, slippingTension_AC__Crank), SpanForce(mode_Crank__TensionerPulley, slippingTension_Crank__TensionerPulley))  (halts)
    label SlipHaltGuardName("Crank")
    on switch: compute the kinematics
    on switch: halt_ = Located(kSources, 1, SlipHaltMessage(slipRing, 0, "Crank", t, SpanForce(mode_AC__Crank, slippingTension_AC__Crank), SpanForce(mode_Crank__TensionerPulley, slippingTension_Crank__TensionerPulley), centrifugal_))
  kGuard_TensionerPulley_Slip = SlipGuard(slipMode_TensionerPulley, SpanForce(mode_Crank__TensionerPulley, slippingTension_Crank__TensionerPulley), SpanForce(mode_TensionerPulley__WaterPump, slippingTension_TensionerPulley__WaterPump), centrifugal_, CapstanLimit(kSlipFriction_TensionerPulley, CurrentWrap(partials_Crank__TensionerPulley.unit.x, partials_Crank__TensionerPulley.unit.y, partials_TensionerPulley__WaterPump.unit.x, partials_TensionerPulley__WaterPump.unit.y, 1, 1.7099206681697834)), slipRate_TensionerPulley)
    label SlipGuardName("TensionerPulley", slipMode_TensionerPulley)
    on switch: compute the kinematics
    on switch: slipMode_TensionerPulley = SlipModeAfterSwitch(slipMode_TensionerPulley, SpanForce(mode_Crank__TensionerPulley, slippingTension_Crank__TensionerPulley), SpanForce(mode_TensionerPulley__WaterPump, slippingTension_TensionerPulley__WaterPump), centrifugal_, CapstanLimit(kSlipFriction_TensionerPulley, CurrentWrap(partials_Crank__TensionerPulley.unit.x, partials_Crank__TensionerPulley.unit.y, partials_TensionerPulley__WaterPump.unit.x, partials_TensionerPulley__WaterPump.unit.y, 1, 1.7099206681697834)))
  kGuard_TensionerPulley_LiftsOff = SlipHaltGuard(slipRing, centrifugal_, 1, SpanForce(mode_Crank__TensionerPulley, slippingTension_Crank__TensionerPulley), SpanForce(mode_TensionerPulley__WaterPump, slippingTension_TensionerPulley__WaterPump))  (halts)
    label SlipHaltGuardName("TensionerPulley")
    on switch: compute the kinematics
    on switch: halt_ = Located(kSources, 3, SlipHaltMessage(slipRing, 1, "TensionerPulley", t, SpanForce(mode_Crank__TensionerPulley, slippingTension_Crank__TensionerPulley), SpanForce(mode_TensionerPulley__WaterPump, slippingTension_TensionerPulley__WaterPump), centrifugal_))
  kGuard_WaterPump_Slip = SlipGuard(slipMode_WaterPump, SpanForce(mode_TensionerPulley__WaterPump, slippingTension_TensionerPulley__WaterPump), SpanForce(mode_WaterPump__Alternator, slippingTension_WaterPump__Alternator), centrifugal_, CapstanLimit(kSlipFriction_WaterPump, CurrentWrap(partials_TensionerPulley__WaterPump.unit.x, partials_TensionerPulley__WaterPump.unit.y, kDirectionX_WaterPump__Alternator, kDirectionY_WaterPump__Alternator, -1, 1.595411618297304)), slipRate_WaterPump)
    label SlipGuardName("WaterPump", slipMode_WaterPump)
    on switch: compute the kinematics
    on switch: slipMode_WaterPump = SlipModeAfterSwitch(slipMode_WaterPump, SpanForce(mode_TensionerPulley__WaterPump, slippingTension_TensionerPulley__WaterPump), SpanForce(mode_WaterPump__Alternator, slippingTension_WaterPump__Alternator), centrifugal_, CapstanLimit(kSlipFriction_WaterPump, CurrentWrap(partials_TensionerPulley__WaterPump.unit.x, partials_TensionerPulley__WaterPump.unit.y, kDirectionX_WaterPump__Alternator, kDirectionY_WaterPump__Alternator, -1, 1.595411618297304)))
  kGuard_WaterPump_LiftsOff = SlipHaltGuard(slipRing, centrifugal_, 2, SpanForce(mode_TensionerPulley__WaterPump, slippingTension_TensionerPulley__WaterPump), SpanForce(mode_WaterPump__Alternator, slippingTension_WaterPump__Alternator))  (halts)
    label SlipHaltGuardName("WaterPump")
    on switch: compute the kinematics
    on switch: halt_ = Located(kSources, 4, SlipHaltMessage(slipRing, 2, "WaterPump", t, SpanForce(mode_TensionerPulley__WaterPump, slippingTension_TensionerPulley__WaterPump), SpanForce(mode_WaterPump__Alternator, slippingTension_WaterPump__Alternator), centrifugal_))
  kGuard_Alternator_Slip = SlipGuard(slipMode_Alternator, SpanForce(mode_WaterPump__Alternator, slippingTension_WaterPump__Alternator), SpanForce(mode_Alternator__Idler, slippingTension_Alternator__Idler), centrifugal_, kCapstan_Alternator, slipRate_Alternator)
    label SlipGuardName("Alternator", slipMode_Alternator)
    on switch: compute the kinematics
    on switch: slipMode_Alternator = SlipModeAfterSwitch(slipMode_Alternator, SpanForce(mode_WaterPump__Alternator, slippingTension_WaterPump__Alternator), SpanForce(mode_Alternator__Idler, slippingTension_Alternator__Idler), centrifugal_, kCapstan_Alternator)
  kGuard_Alternator_LiftsOff = SlipHaltGuard(slipRing, centrifugal_, 3, SpanForce(mode_WaterPump__Alternator, slippingTension_WaterPump__Alternator), SpanForce(mode_Alternator__Idler, slippingTension_Alternator__Idler))  (halts)
    label SlipHaltGuardName("Alternator")
    on switch: compute the kinematics
    on switch: halt_ = Located(kSources, 5, SlipHaltMessage(slipRing, 3, "Alternator", t, SpanForce(mode_WaterPump__Alternator, slippingTension_WaterPump__Alternator), SpanForce(mode_Alternator__Idler, slippingTension_Alternator__Idler), centrifugal_))
  kGuard_Idler_Slip = SlipGuard(slipMode_Idler, SpanForce(mode_Alternator__Idler, slippingTension_Alternator__Idler), SpanForce(mode_Idler__SteeringPump, slippingTension_Idler__SteeringPump), centrifugal_, kCapstan_Idler, slipRate_Idler)
    label SlipGuardName("Idler", slipMode_Idler)
    on switch: compute the kinematics
    on switch: slipMode_Idler = SlipModeAfterSwitch(slipMode_Idler, SpanForce(mode_Alternator__Idler, slippingTension_Alternator__Idler), SpanForce(mode_Idler__SteeringPump, slippingTension_Idler__SteeringPump), centrifugal_, kCapstan_Idler)
  kGuard_Idler_LiftsOff = SlipHaltGuard(slipRing, centrifugal_, 4, SpanForce(mode_Alternator__Idler, slippingTension_Alternator__Idler), SpanForce(mode_Idler__SteeringPump, slippingTension_Idler__SteeringPump))  (halts)
    label SlipHaltGuardName("Idler")
    on switch: compute the kinematics
    on switch: halt_ = Located(kSources, 8, SlipHaltMessage(slipRing, 4, "Idler", t, SpanForce(mode_Alternator__Idler, slippingTension_Alternator__Idler), SpanForce(mode_Idler__SteeringPump, slippingTension_Idler__SteeringPump), centrifugal_))
  kGuard_SteeringPump_Slip = SlipGuard(slipMode_SteeringPump, SpanForce(mode_Idler__SteeringPump, slippingTension_Idler__SteeringPump), SpanForce(mode_SteeringPump__AC, slippingTension_SteeringPump__AC), centrifugal_, kCapstan_SteeringPump, slipRate_SteeringPump)
    label SlipGuardName("SteeringPump", slipMode_SteeringPump)
    on switch: compute the kinematics
    on switch: slipMode_SteeringPump = SlipModeAfterSwitch(slipMode_SteeringPump, SpanForce(mode_Idler__SteeringPump, slippingTension_Idler__SteeringPump), SpanForce(mode_SteeringPump__AC, slippingTension_SteeringPump__AC), centrifugal_, kCapstan_SteeringPump)
  kGuard_SteeringPump_LiftsOff = SlipHaltGuard(slipRing, centrifugal_, 5, SpanForce(mode_Idler__SteeringPump, slippingTension_Idler__SteeringPump), SpanForce(mode_SteeringPump__AC, slippingTension_SteeringPump__AC))  (halts)
    label SlipHaltGuardName("SteeringPump")
    on switch: compute the kinematics
    on switch: halt_ = Located(kSources, 9, SlipHaltMessage(slipRing, 5, "SteeringPump", t, SpanForce(mode_Idler__SteeringPump, slippingTension_Idler__SteeringPump), SpanForce(mode_SteeringPump__AC, slippingTension_SteeringPump__AC), centrifugal_))
  kGuard_AC_Slip = SlipGuard(slipMode_AC, SpanForce(mode_SteeringPump__AC, slippingTension_SteeringPump__AC), SpanForce(mode_AC__Crank, slippingTension_AC__Crank), centrifugal_, kCapstan_AC, slipRate_AC)
    label SlipGuardName("AC", slipMode_AC)
    on switch: compute the kinematics
    on switch: slipMode_AC = SlipModeAfterSwitch(slipMode_AC, SpanForce(mode_SteeringPump__AC, slippingTension_SteeringPump__AC), SpanForce(mode_AC__Crank, slippingTension_AC__Crank), centrifugal_, kCapstan_AC)
  kGuard_AC_LiftsOff = SlipHaltGuard(slipRing, centrifugal_, 6, SpanForce(mode_SteeringPump__AC, slippingTension_SteeringPump__AC), SpanForce(mode_AC__Crank, slippingTension_AC__Crank))  (halts)
    label SlipHaltGuardName("AC")
    on switch: compute the kinematics
    on switch: halt_ = Located(kSources, 10, SlipHaltMessage(slipRing, 6, "AC", t, SpanForce(mode_SteeringPump__AC, slippingTension_SteeringPump__AC), SpanForce(mode_AC__Crank, slippingTension_AC__Crank), centrifugal_))

after the switches
  compute the kinematics
  armMode_Tensioner = ArmModeAtRest(armMode_Tensioner, kArmRate_Tensioner, kFriction_Tensioner, kIntoBelt_Tensioner, other_Tensioner)

reset
  halt_ = ""
  stopMode_Tensioner = StopModeOf(kStops_Tensioner, kNominalAngle_Tensioner + kArmAngle_Tensioner)
  slipMode_Crank = Stuck
  slipMode_TensionerPulley = Stuck
  slipMode_WaterPump = Stuck
  slipMode_Alternator = Stuck
  slipMode_Idler = Stuck
  slipMode_SteeringPump = Stuck
  slipMode_AC = Stuck
  compute the kinematics
  mode_Crank__TensionerPulley = SpanModeOf(slippingTension_Crank__TensionerPulley)
  mode_TensionerPulley__WaterPump = SpanModeOf(slippingTension_TensionerPulley__WaterPump)
  mode_WaterPump__Alternator = SpanModeOf(slippingTension_WaterPump__Alternator)
  mode_Alternator__Idler = SpanModeOf(slippingTension_Alternator__Idler)
  mode_Idler__SteeringPump = SpanModeOf(slippingTension_Idler__SteeringPump)
  mode_SteeringPump__AC = SpanModeOf(slippingTension_SteeringPump__AC)
  mode_AC__Crank = SpanModeOf(slippingTension_AC__Crank)
  compute the kinematics
  armMode_Tensioner = ModeOfRate(kFriction_Tensioner, kIntoBelt_Tensioner, rate_Tensioner, other_Tensioner)
  clutchOffset_OAP = 0
  clutchMode_OAP = static_ ? Engaged : ClutchModeOf(relativeAngle_OAP, relativeRate_OAP)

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
  out 8 AlternatorRotor.speed [rpm] = nominalSpeed_Alternator + kRate_AlternatorRotor
  out 9 Crank->TensionerPulley.force [N] = SpanForce(mode_Crank__TensionerPulley, slippingTension_Crank__TensionerPulley)
  out 10 TensionerPulley->WaterPump.force [N] = SpanForce(mode_TensionerPulley__WaterPump, slippingTension_TensionerPulley__WaterPump)
  out 11 WaterPump->Alternator.force [N] = SpanForce(mode_WaterPump__Alternator, slippingTension_WaterPump__Alternator)
  out 12 Alternator->Idler.force [N] = SpanForce(mode_Alternator__Idler, slippingTension_Alternator__Idler)
  out 13 Idler->SteeringPump.force [N] = SpanForce(mode_Idler__SteeringPump, slippingTension_Idler__SteeringPump)
  out 14 SteeringPump->AC.force [N] = SpanForce(mode_SteeringPump__AC, slippingTension_SteeringPump__AC)
  out 15 AC->Crank.force [N] = SpanForce(mode_AC__Crank, slippingTension_AC__Crank)
  out 16 Crank.hub_load [N] = HubLoad(SpanForce(mode_AC__Crank, slippingTension_AC__Crank), kDirectionX_AC__Crank, kDirectionY_AC__Crank, SpanForce(mode_Crank__TensionerPulley, slippingTension_Crank__TensionerPulley), partials_Crank__TensionerPulley.unit.x, partials_Crank__TensionerPulley.unit.y, centrifugal_)
  out 17 Crank.hub_load_direction [deg] = HubLoadDirection(SpanForce(mode_AC__Crank, slippingTension_AC__Crank), kDirectionX_AC__Crank, kDirectionY_AC__Crank, SpanForce(mode_Crank__TensionerPulley, slippingTension_Crank__TensionerPulley), partials_Crank__TensionerPulley.unit.x, partials_Crank__TensionerPulley.unit.y, centrifugal_, kHubDirection_Crank)
  out 18 Crank.slip_margin [1] = SlipMargin(SpanForce(mode_AC__Crank, slippingTension_AC__Crank), SpanForce(mode_Crank__TensionerPulley, slippingTension_Crank__TensionerPulley), centrifugal_, 0.8, CurrentWrap(kDirectionX_AC__Crank, kDirectionY_AC__Crank, partials_Crank__TensionerPulley.unit.x, partials_Crank__TensionerPulley.unit.y, -1, 2.5174241072007133))
  out 19 TensionerPulley.hub_load [N] = HubLoad(SpanForce(mode_Crank__TensionerPulley, slippingTension_Crank__TensionerPulley), partials_Crank__TensionerPulley.unit.x, partials_Crank__TensionerPulley.unit.y, SpanForce(mode_TensionerPulley__WaterPump, slippingTension_TensionerPulley__WaterPump), partials_TensionerPulley__WaterPump.unit.x, partials_TensionerPulley__WaterPump.unit.y, centrifugal_)
  out 20 TensionerPulley.hub_load_direction [deg] = HubLoadDirection(SpanForce(mode_Crank__TensionerPulley, slippingTension_Crank__TensionerPulley), partials_Crank__TensionerPulley.unit.x, partials_Crank__TensionerPulley.unit.y, SpanForce(mode_TensionerPulley__WaterPump, slippingTension_TensionerPulley__WaterPump), partials_TensionerPulley__WaterPump.unit.x, partials_TensionerPulley__WaterPump.unit.y, centrifugal_, kHubDirection_TensionerPulley)
  out 21 TensionerPulley.slip_margin [1] = SlipMargin(SpanForce(mode_Crank__TensionerPulley, slippingTension_Crank__TensionerPulley), SpanForce(mode_TensionerPulley__WaterPump, slippingTension_TensionerPulley__WaterPump), centrifugal_, 0.273616114660535, CurrentWrap(partials_Crank__TensionerPulley.unit.x, partials_Crank__TensionerPulley.unit.y, partials_TensionerPulley__WaterPump.unit.x, partials_TensionerPulley__WaterPump.unit.y, 1, 1.7099206681697834))
  out 22 WaterPump.hub_load [N] = HubLoad(SpanForce(mode_TensionerPulley__WaterPump, slippingTension_TensionerPulley__WaterPump), partials_TensionerPulley__WaterPump.unit.x, partials_TensionerPulley__WaterPump.unit.y, SpanForce(mode_WaterPump__Alternator, slippingTension_WaterPump__Alternator), kDirectionX_WaterPump__Alternator, kDirectionY_WaterPump__Alternator, centrifugal_)
  out 23 WaterPump.hub_load_direction [deg] = HubLoadDirection(SpanForce(mode_TensionerPulley__WaterPump, slippingTension_TensionerPulley__WaterPump), partials_TensionerPulley__WaterPump.unit.x, partials_TensionerPulley__WaterPump.unit.y, SpanForce(mode_WaterPump__Alternator, slippingTension_WaterPump__Alternator), kDirectionX_WaterPump__Alternator, kDirectionY_WaterPump__Alternator, centrifugal_, kHubDirection_WaterPump)
  out 24 WaterPump.slip_margin [1] = SlipMargin(SpanForce(mode_TensionerPulley__WaterPump, slippingTension_TensionerPulley__WaterPump), SpanForce(mode_WaterPump__Alternator, slippingTension_WaterPump__Alternator), centrifugal_, 0.8, CurrentWrap(partials_TensionerPulley__WaterPump.unit.x, partials_TensionerPulley__WaterPump.unit.y, kDirectionX_WaterPump__Alternator, kDirectionY_WaterPump__Alternator, -1, 1.595411618297304))
  out 25 Alternator.hub_load [N] = HubLoad(SpanForce(mode_WaterPump__Alternator, slippingTension_WaterPump__Alternator), kDirectionX_WaterPump__Alternator, kDirectionY_WaterPump__Alternator, SpanForce(mode_Alternator__Idler, slippingTension_Alternator__Idler), kDirectionX_Alternator__Idler, kDirectionY_Alternator__Idler, centrifugal_)
  out 26 Alternator.hub_load_direction [deg] = HubLoadDirection(SpanForce(mode_WaterPump__Alternator, slippingTension_WaterPump__Alternator), kDirectionX_WaterPump__Alternator, kDirectionY_WaterPump__Alternator, SpanForce(mode_Alternator__Idler, slippingTension_Alternator__Idler), kDirectionX_Alternator__Idler, kDirectionY_Alternator__Idler, centrifugal_, kHubDirection_Alternator)
  out 27 Alternator.slip_margin [1] = SlipMargin(SpanForce(mode_WaterPump__Alternator, slippingTension_WaterPump__Alternator), SpanForce(mode_Alternator__Idler, slippingTension_Alternator__Idler), centrifugal_, 0.8, CurrentWrap(kDirectionX_WaterPump__Alternator, kDirectionY_WaterPump__Alternator, kDirectionX_Alternator__Idler, kDirectionY_Alternator__Idler, -1, 1.988040433207027))
  out 28 Idler.hub_load [N] = HubLoad(SpanForce(mode_Alternator__Idler, slippingTension_Alternator__Idler), kDirectionX_Alternator__Idler, kDirectionY_Alternator__Idler, SpanForce(mode_Idler__SteeringPump, slippingTension_Idler__SteeringPump), kDirectionX_Idler__SteeringPump, kDirectionY_Idler__SteeringPump, centrifugal_)
  out 29 Idler.hub_load_direction [deg] = HubLoadDirection(SpanForce(mode_Alternator__Idler, slippingTension_Alternator__Idler), kDirectionX_Alternator__Idler, kDirectionY_Alternator__Idler, SpanForce(mode_Idler__SteeringPump, slippingTension_Idler__SteeringPump), kDirectionX_Idler__SteeringPump, kDirectionY_Idler__SteeringPump, centrifugal_, kHubDirection_Idler)
  out 30 Idler.slip_margin [1] = SlipMargin(SpanForce(mode_Alternator__Idler, slippingTension_Alternator__Idler), SpanForce(mode_Idler__SteeringPump, slippingTension_Idler__SteeringPump), centrifugal_, 0.273616114660535, CurrentWrap(kDirectionX_Alternator__Idler, kDirectionY_Alternator__Idler, kDirectionX_Idler__SteeringPump, kDirectionY_Idler__SteeringPump, 1, 1.5398067388325307))
  out 31 SteeringPump.hub_load [N] = HubLoad(SpanForce(mode_Idler__SteeringPump, slippingTension_Idler__SteeringPump), kDirectionX_Idler__SteeringPump, kDirectionY_Idler__SteeringPump, SpanForce(mode_SteeringPump__AC, slippingTension_SteeringPump__AC), kDirectionX_SteeringPump__AC, kDirectionY_SteeringPump__AC, centrifugal_)
  out 32 SteeringPump.hub_load_direction [deg] = HubLoadDirection(SpanForce(mode_Idler__SteeringPump, slippingTension_Idler__SteeringPump), kDirectionX_Idler__SteeringPump, kDirectionY_Idler__SteeringPump, SpanForce(mode_SteeringPump__AC, slippingTension_SteeringPump__AC), kDirectionX_SteeringPump__AC, kDirectionY_SteeringPump__AC, centrifugal_, kHubDirection_SteeringPump)
  out 33 SteeringPump.slip_margin [1] = SlipMargin(SpanForce(mode_Idler__SteeringPump, slippingTension_Idler__SteeringPump), SpanForce(mode_SteeringPump__AC, slippingTension_SteeringPump__AC), centrifugal_, 0.8, CurrentWrap(kDirectionX_Idler__SteeringPump, kDirectionY_Idler__SteeringPump, kDirectionX_SteeringPump__AC, kDirectionY_SteeringPump__AC, -1, 1.7994101311128774))
  out 34 AC.hub_load [N] = HubLoad(SpanForce(mode_SteeringPump__AC, slippingTension_SteeringPump__AC), kDirectionX_SteeringPump__AC, kDirectionY_SteeringPump__AC, SpanForce(mode_AC__Crank, slippingTension_AC__Crank), kDirectionX_AC__Crank, kDirectionY_AC__Crank, centrifugal_)
  out 35 AC.hub_load_direction [deg] = HubLoadDirection(SpanForce(mode_SteeringPump__AC, slippingTension_SteeringPump__AC), kDirectionX_SteeringPump__AC, kDirectionY_SteeringPump__AC, SpanForce(mode_AC__Crank, slippingTension_AC__Crank), kDirectionX_AC__Crank, kDirectionY_AC__Crank, centrifugal_, kHubDirection_AC)
  out 36 AC.slip_margin [1] = SlipMargin(SpanForce(mode_SteeringPump__AC, slippingTension_SteeringPump__AC), SpanForce(mode_AC__Crank, slippingTension_AC__Crank), centrifugal_, 0.8, CurrentWrap(kDirectionX_SteeringPump__AC, kDirectionY_SteeringPump__AC, kDirectionX_AC__Crank, kDirectionY_AC__Crank, -1, 1.632626424363979))
  out 37 Tensioner.angle [deg] = angle_Tensioner
  out 38 Tensioner.displacement [mm] = ArmDisplacement(kArmLength_Tensioner, kIntoBelt_Tensioner, angle_Tensioner, kNominalAngle_Tensioner)
  out 39 Tensioner.belt_torque [N*m] = belt_Tensioner
  out 40 Tensioner.locked [1] = LockedFraction(armMode_Tensioner)
  out 41 OAP.speed_difference [rpm] = relativeRate_OAP
  out 42 OAP.torque [N*m] = torque_OAP
  out 43 OAP.windup [deg] = EngagedWindUp(clutchMode_OAP, windUp_OAP)
  out 44 OAP.engaged [1] = EngagedFraction(clutchMode_OAP)
  out 45 Crank.slip [%] = slipRate_Crank / beltSpeed_
  out 46 Crank.slip_distance [mm] = kSlip_Crank
  out 47 Crank.slipping [1] = SlippingFraction(slipMode_Crank)
  out 48 Crank.slip_power [W] = SlipDissipation(SpanForce(mode_AC__Crank, slippingTension_AC__Crank), SpanForce(mode_Crank__TensionerPulley, slippingTension_Crank__TensionerPulley), slipRate_Crank)
  out 49 TensionerPulley.slip [%] = slipRate_TensionerPulley / beltSpeed_
  out 50 TensionerPulley.slip_distance [mm] = kSlip_TensionerPulley
  out 51 TensionerPulley.slipping [1] = SlippingFraction(slipMode_TensionerPulley)
  out 52 TensionerPulley.slip_power [W] = SlipDissipation(SpanForce(mode_Crank__TensionerPulley, slippingTension_Crank__TensionerPulley), SpanForce(mode_TensionerPulley__WaterPump, slippingTension_TensionerPulley__WaterPump), slipRate_TensionerPulley)
  out 53 WaterPump.slip [%] = slipRate_WaterPump / beltSpeed_
  out 54 WaterPump.slip_distance [mm] = kSlip_WaterPump
  out 55 WaterPump.slipping [1] = SlippingFraction(slipMode_WaterPump)
  out 56 WaterPump.slip_power [W] = SlipDissipation(SpanForce(mode_TensionerPulley__WaterPump, slippingTension_TensionerPulley__WaterPump), SpanForce(mode_WaterPump__Alternator, slippingTension_WaterPump__Alternator), slipRate_WaterPump)
  out 57 Alternator.slip [%] = slipRate_Alternator / beltSpeed_
  out 58 Alternator.slip_distance [mm] = kSlip_Alternator
  out 59 Alternator.slipping [1] = SlippingFraction(slipMode_Alternator)
  out 60 Alternator.slip_power [W] = SlipDissipation(SpanForce(mode_WaterPump__Alternator, slippingTension_WaterPump__Alternator), SpanForce(mode_Alternator__Idler, slippingTension_Alternator__Idler), slipRate_Alternator)
  out 61 Idler.slip [%] = slipRate_Idler / beltSpeed_
  out 62 Idler.slip_distance [mm] = kSlip_Idler
  out 63 Idler.slipping [1] = SlippingFraction(slipMode_Idler)
  out 64 Idler.slip_power [W] = SlipDissipation(SpanForce(mode_Alternator__Idler, slippingTension_Alternator__Idler), SpanForce(mode_Idler__SteeringPump, slippingTension_Idler__SteeringPump), slipRate_Idler)
  out 65 SteeringPump.slip [%] = slipRate_SteeringPump / beltSpeed_
  out 66 SteeringPump.slip_distance [mm] = kSlip_SteeringPump
  out 67 SteeringPump.slipping [1] = SlippingFraction(slipMode_SteeringPump)
  out 68 SteeringPump.slip_power [W] = SlipDissipation(SpanForce(mode_Idler__SteeringPump, slippingTension_Idler__SteeringPump), SpanForce(mode_SteeringPump__AC, slippingTension_SteeringPump__AC), slipRate_SteeringPump)
  out 69 AC.slip [%] = slipRate_AC / beltSpeed_
  out 70 AC.slip_distance [mm] = kSlip_AC
  out 71 AC.slipping [1] = SlippingFraction(slipMode_AC)
  out 72 AC.slip_power [W] = SlipDissipation(SpanForce(mode_SteeringPump__AC, slippingTension_SteeringPump__AC), SpanForce(mode_AC__Crank, slippingTension_AC__Crank), slipRate_AC)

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
  e += SpringEnergy(kSpringTorque_Tensioner, kSpringRate_Tensioner, kIntoBelt_Tensioner, angle_Tensioner, kNominalAngle_Tensioner)
  e += 0.5 * kInertia_AlternatorRotor * kRate_AlternatorRotor * kRate_AlternatorRotor
  e += ClutchEnergy(kClutch_OAP, clutchMode_OAP, windUp_OAP)

dissipated power (returns p)
  compute the kinematics
  p: double [W] = 0
  p += SpanDissipation(kParameters_Crank__TensionerPulley, mode_Crank__TensionerPulley, stretch_Crank__TensionerPulley, slippingStretchRate_Crank__TensionerPulley)
  p += SpanDissipation(kParameters_TensionerPulley__WaterPump, mode_TensionerPulley__WaterPump, stretch_TensionerPulley__WaterPump, slippingStretchRate_TensionerPulley__WaterPump)
  p += SpanDissipation(kParameters_WaterPump__Alternator, mode_WaterPump__Alternator, stretch_WaterPump__Alternator, slippingStretchRate_WaterPump__Alternator)
  p += SpanDissipation(kParameters_Alternator__Idler, mode_Alternator__Idler, stretch_Alternator__Idler, slippingStretchRate_Alternator__Idler)
  p += SpanDissipation(kParameters_Idler__SteeringPump, mode_Idler__SteeringPump, stretch_Idler__SteeringPump, slippingStretchRate_Idler__SteeringPump)
  p += SpanDissipation(kParameters_SteeringPump__AC, mode_SteeringPump__AC, stretch_SteeringPump__AC, slippingStretchRate_SteeringPump__AC)
  p += SpanDissipation(kParameters_AC__Crank, mode_AC__Crank, stretch_AC__Crank, slippingStretchRate_AC__Crank)
  p += StopDissipation(kStops_Tensioner, stopMode_Tensioner, angle_Tensioner, rate_Tensioner)
  p += FrictionDissipation(kFriction_Tensioner, armMode_Tensioner, rate_Tensioner)
  p += ClutchDissipation(kClutch_OAP, clutchMode_OAP, relativeRate_OAP)
  p += SlipDissipation(SpanForce(mode_AC__Crank, slippingTension_AC__Crank), SpanForce(mode_Crank__TensionerPulley, slippingTension_Crank__TensionerPulley), slipRate_Crank)
  p += SlipDissipation(SpanForce(mode_Crank__TensionerPulley, slippingTension_Crank__TensionerPulley), SpanForce(mode_TensionerPulley__WaterPump, slippingTension_TensionerPulley__WaterPump), slipRate_TensionerPulley)
  p += SlipDissipation(SpanForce(mode_TensionerPulley__WaterPump, slippingTension_TensionerPulley__WaterPump), SpanForce(mode_WaterPump__Alternator, slippingTension_WaterPump__Alternator), slipRate_WaterPump)
  p += SlipDissipation(SpanForce(mode_WaterPump__Alternator, slippingTension_WaterPump__Alternator), SpanForce(mode_Alternator__Idler, slippingTension_Alternator__Idler), slipRate_Alternator)
  p += SlipDissipation(SpanForce(mode_Alternator__Idler, slippingTension_Alternator__Idler), SpanForce(mode_Idler__SteeringPump, slippingTension_Idler__SteeringPump), slipRate_Idler)
  p += SlipDissipation(SpanForce(mode_Idler__SteeringPump, slippingTension_Idler__SteeringPump), SpanForce(mode_SteeringPump__AC, slippingTension_SteeringPump__AC), slipRate_SteeringPump)
  p += SlipDissipation(SpanForce(mode_SteeringPump__AC, slippingTension_SteeringPump__AC), SpanForce(mode_AC__Crank, slippingTension_AC__Crank), slipRate_AC)

infeasibility
  compute the kinematics
  return if not empty: Located(kSources, 2, ArmInfeasibility("Tensioner", kStops_Tensioner, angle_Tensioner, MakePulleyDisc("TensionerPulley", position_Tensioner.center, kRadius_TensionerPulley), [MakePulleyDisc("Crank", kCenter_Crank, kRadius_Crank), MakePulleyDisc("WaterPump", kCenter_WaterPump, kRadius_WaterPump), MakePulleyDisc("Alternator", kCenter_Alternator, kRadius_Alternator), MakePulleyDisc("Idler", kCenter_Idler, kRadius_Idler), MakePulleyDisc("SteeringPump", kCenter_SteeringPump, kRadius_SteeringPump), MakePulleyDisc("AC", kCenter_AC, kRadius_AC)]))
