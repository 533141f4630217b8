"""The exceptions the engine raises (the extension raises these classes by name)."""

# FastFiz's precondition bits (spec §8), as TableState::isPhysicallyPossible returns them.
PRECONDITION_BITS = {
    1: "BAD_A_VAL",
    2: "BAD_B_VAL",
    4: "BAD_THETA_VAL",
    8: "BAD_PHI_VAL",
    16: "BAD_V_VAL",
    32: "BAD_X_VAL",
    64: "BAD_Y_VAL",
    128: "CUE_STICK_COLLISION",
    256: "BALL_OVERLAP",
}


class BadShot(ValueError):
    """The shot fails FastFiz's preconditions (BadShotException INVALID_CUE_PARAMS).

    ``bits`` holds FastFiz's precondition bits; ``flags`` their names.
    """

    def __init__(self, message, bits):
        super().__init__(message)
        self.bits = int(bits)
        self.flags = [name for bit, name in PRECONDITION_BITS.items() if self.bits & bit]


class SimulationError(RuntimeError):
    """FastFiz gave up on the shot (POOLFIZ_ERROR, or its zero-vector error string)."""
