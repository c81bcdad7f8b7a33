TensionerRigHydraulic holds test rigs only: it has no equations of motion
