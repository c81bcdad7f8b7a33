equations of drive MeasuredExcitation (2 states, 1 coordinates, 2 guards, 11 outputs)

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

constants
  kSourcePositions: list of SourcePosition = [MakeSourcePosition("belt PK6", 5, 8), MakeSourcePosition("pulley Crank", 8, 10), MakeSourcePosition("pulley Alternator", 5, 10), MakeSourcePosition("excitation Measured", 9, 14), MakeSourcePosition("analysis Idle", 7, 12)]
  kSources: SourceTable = MakeSourceTable("measured-excitation.belt", kSourcePositions)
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
  kSeriesCrankAngle: list of double [rad] = [0, 0.08726646259971647, 0.17453292519943295, 0.2617993877991494, 0.3490658503988659, 0.4363323129985824, 0.5235987755982988, 0.6108652381980153, 0.6981317007977318, 0.7853981633974483, 0.8726646259971648, 0.9599310885968814, 1.0471975511965976, 1.1344640137963142, 1.2217304763960306, 1.3089969389957472, 1.3962634015954636, 1.4835298641951802, 1.5707963267948966, 1.658062789394613, 1.7453292519943295, 1.8325957145940461, 1.9198621771937627, 2.007128639793479, 2.0943951023931953, 2.181661564992912, 2.2689280275926285, 2.356194490192345, 2.443460952792061, 2.530727415391778, 2.6179938779914944, 2.705260340591211, 2.792526803190927, 2.879793265790643, 2.9670597283903604, 3.0543261909900767, 3.141592653589793, 3.2288591161895095, 3.316125578789226, 3.4033920413889427, 3.490658503988659, 3.5779249665883754, 3.6651914291880923, 3.7524578917878086, 3.8397243543875255, 3.926990816987241, 4.014257279586958, 4.101523742186674, 4.1887902047863905, 4.276056667386108, 4.363323129985824, 4.4505895925855405, 4.537856055185257, 4.625122517784973, 4.71238898038469, 4.799655442984406, 4.886921905584122, 4.974188368183839, 5.061454830783556, 5.148721293383272, 5.235987755982989, 5.323254218582705, 5.410520681182422, 5.497787143782138, 5.585053606381854, 5.672320068981571, 5.759586531581286, 5.846852994181004, 5.934119456780721, 6.021385919380438, 6.1086523819801535, 6.195918844579869, 6.283185307179586, 6.370451769779303, 6.457718232379019, 6.544984694978735, 6.632251157578452, 6.719517620178169, 6.806784082777885, 6.894050545377602, 6.981317007977318, 7.0685834705770345, 7.155849933176751, 7.243116395776468, 7.3303828583761845, 7.417649320975901, 7.504915783575617, 7.592182246175334, 7.679448708775051, 7.766715171374766, 7.853981633974482, 7.941248096574199, 8.028514559173916, 8.115781021773632, 8.203047484373348, 8.290313946973065, 8.377580409572781, 8.464846872172497, 8.552113334772216, 8.639379797371932, 8.726646259971648, 8.813912722571365, 8.901179185171081, 8.988445647770797, 9.075712110370514, 9.16297857297023, 9.250245035569947, 9.337511498169663, 9.42477796076938, 9.512044423369096, 9.599310885968812, 9.686577348568528, 9.773843811168245, 9.861110273767961, 9.948376736367678, 10.035643198967396, 10.122909661567112, 10.210176124166829, 10.297442586766543, 10.384709049366261, 10.471975511965978, 10.559241974565696, 10.64650843716541, 10.733774899765127, 10.821041362364843, 10.908307824964558, 10.995574287564276, 11.082840750163992, 11.170107212763709, 11.257373675363425, 11.344640137963141, 11.431906600562858, 11.519173063162572, 11.606439525762292, 11.693705988362009, 11.780972450961723, 11.868238913561441, 11.955505376161158, 12.042771838760876, 12.13003830136059, 12.217304763960307, 12.304571226560023, 12.391837689159738, 12.479104151759456]
  kSeriesDeviation: list of double [rad] = [0.00025103070631434443, 0.0038622041951532123, 0.007193252339046989, 0.010075087640062467, 0.012398435033732277, 0.014117514533776613, 0.01524183818461884, 0.015819489807151404, 0.01591642539380717, 0.015597536286175285, 0.014913873364876585, 0.013898353539603687, 0.012569739099815522, 0.010942795530983967, 0.009039950313997151, 0.006900944595922979, 0.004586288941928099, 0.0021738424899439774, -0.00025103070631434443, -0.002608638913200805, -0.004837302194949923, -0.006900944595922979, -0.008788937060975326, -0.01050799910772714, -0.012067695140479354, -0.013463557116346858, -0.01466284265856224, -0.015597536286175285, -0.016167438646828992, -0.01625428623040823, -0.01574389959724753, -0.014552293503740921, -0.012649465740046623, -0.010075087640062467, -0.006942221632732645, -0.0034274077718963844, 0.00025103070631434443, 0.0038622041951532123, 0.007193252339046989, 0.010075087640062467, 0.012398435033732277, 0.014117514533776613, 0.01524183818461884, 0.015819489807151404, 0.01591642539380717, 0.015597536286175285, 0.014913873364876585, 0.013898353539603687, 0.012569739099815522, 0.010942795530983967, 0.009039950313997151, 0.006900944595922979, 0.004586288941928099, 0.0021738424899439774, -0.00025103070631434443, -0.002608638913200805, -0.004837302194949923, -0.006900944595922979, -0.008788937060975326, -0.01050799910772714, -0.012067695140479354, -0.013463557116346858, -0.01466284265856224, -0.015597536286175285, -0.016167438646828992, -0.01625428623040823, -0.01574389959724753, -0.014552293503740921, -0.012649465740046623, -0.010075087640062467, -0.006942221632732645, -0.0034274077718963844, 0.00025103070631434443, 0.0038622041951532123, 0.007193252339046989, 0.010075087640062467, 0.012398435033732277, 0.014117514533776613, 0.01524183818461884, 0.015819489807151404, 0.01591642539380717, 0.015597536286175285, 0.014913873364876585, 0.013898353539603687, 0.012569739099815522, 0.010942795530983967, 0.009039950313997151, 0.006900944595922979, 0.004586288941928099, 0.0021738424899439774, -0.00025103070631434443, -0.002608638913200805, -0.004837302194949923, -0.006900944595922979, -0.008788937060975326, -0.01050799910772714, -0.012067695140479354, -0.013463557116346858, -0.01466284265856224, -0.015597536286175285, -0.016167438646828992, -0.01625428623040823, -0.01574389959724753, -0.014552293503740921, -0.012649465740046623, -0.010075087640062467, -0.006942221632732645, -0.0034274077718963844, 0.00025103070631434443, 0.0038622041951532123, 0.007193252339046989, 0.010075087640062467, 0.012398435033732277, 0.014117514533776613, 0.01524183818461884, 0.015819489807151404, 0.01591642539380717, 0.015597536286175285, 0.014913873364876585, 0.013898353539603687, 0.012569739099815522, 0.010942795530983967, 0.009039950313997151, 0.006900944595922979, 0.004586288941928099, 0.0021738424899439774, -0.00025103070631434443, -0.002608638913200805, -0.004837302194949923, -0.006900944595922979, -0.008788937060975326, -0.01050799910772714, -0.012067695140479354, -0.013463557116346858, -0.01466284265856224, -0.015597536286175285, -0.016167438646828992, -0.01625428623040823, -0.01574389959724753, -0.014552293503740921, -0.012649465740046623, -0.010075087640062467, -0.006942221632732645, -0.0034274077718963844]
  series_: PeriodicSpline = MakeSpline(kSeriesCrankAngle, kSeriesDeviation, kCycleAngle)
  kHubDirection_Crank: double [rad] = 1.5707963267948966
  kHubDirection_Alternator: double [rad] = -1.5707963267948966

operating point (from crankSpeed_)
  beltSpeed_ = kRadius_Crank * crankSpeed_
  centrifugal_ = kMassPerLength * beltSpeed_ * beltSpeed_
  nominalSpeed_Crank = beltSpeed_ / kRadius_Crank
  nominalSpeed_Alternator = beltSpeed_ / kRadius_Alternator

kinematics
  crank: CrankMotion [rad, rad/s] = static_ ? FrozenCrank(SeriesExcitation(series_, crankSpeed_, 0).angle) : SeriesExcitation(series_, crankSpeed_, t)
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
