/* A Bladed-style DISCON controller library for the tests of tdsim's DisconController
 * (tests/tdsim/test_discon_controller.cpp): the NREL 5 MW baseline controller of Jonkman,
 * Butterfield, Musial & Scott (2009), NREL/TP-500-38060, section 7, written again from the logic
 * of its DISCON.f90 (J. Jonkman, NREL/NWTC; the ISO C binding version of OpenFAST's
 * reg_tests/r-test/glue-codes/openfast/5MW_Baseline/ServoData/DISCON), independently of
 * tdsim/src/control/baseline_controller.cpp, with no dependency but libc and libm.
 *
 * The records it reads and writes are DISCON.f90's (Bladed User Manual, Appendix A; 1-based):
 * reads 1 status, 2 time, 4/33/34 blade pitch, 10 pitch actuator type (must be 0), 20 generator
 * speed, 49 avcMSG size, 50 accINFILE size, 61 number of blades; writes 35 generator contactor
 * (1), 36 brake (0), 41 yaw torque (0), 42-44 individual pitch demands, 45 collective pitch demand
 * (blade 1's), 46 pitch rate demand (0), 47 generator torque demand, 48 yaw rate (0), 55 and 56 the
 * pitch and torque overrides (0 = yes, the controller's own), 65 logging channels (0), 72, 79, 80,
 * 81 (0). Its state is in static variables, as DISCON.f90's is in SAVE variables: one loaded copy
 * of this library is one controller.
 *
 * Where it differs from DISCON.f90, on purpose (and as tdsim's built-in does; the README of
 * tdsim/src/control says why):
 *  - it computes in double (DISCON.f90: REAL(4)); avrSWAP itself stays float32;
 *  - the speed filter runs at the sample, with alpha = exp(-elapsed CornerFreq), not at every call
 *    (the same when the library is called once per sample time);
 *  - one sample period for torque and pitch (DISCON.f90's VS_DT = PC_DT), taken from the INFILE,
 *    default 0.00125 s; a sample is due when the elapsed (float32) time reaches it within
 *    1e-6 of it plus 4 float32 round-offs of t (DISCON.f90 scales t by 1 + EPSILON instead).
 *
 * INFILE (accINFILE; may be empty for the onshore defaults): lines of "key value", '#' comments.
 *   preset onshore | oc3_hywind   the gains of Jonkman 2009 section 7.2, or of Jonkman (2010),
 *                                 NREL/TP-500-47535, section 7 (PC_KP 0.006275604, PC_KI
 *                                 0.0008965149, constant torque VS_RtPwr/PC_RefSpd in region 3)
 *   sample_time <s>               the controller's period (DT)
 *   fail <message>                makes the first call fail (aviFAIL = -1) with that message
 * An unknown key or an unreadable file fails the first call too.
 *
 * Checkpoints, as OpenFAST's reg-test DISCON.f90 and its FAST_CreateCheckpoint_T /
 * FAST_RestoreFromCheckpoint_T do them (an extension of the Bladed interface): record 1 = -8 packs
 * the whole state (the SAVEd variables and the INFILE's parameters) into the file named by
 * accINFILE, record 1 = -9 unpacks it from there; neither computes a control step. Built with
 * NO_CHECKPOINT (the test library discon_nocheckpoint), both calls do nothing, as in a controller
 * without the extension.
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#define EXPORT __attribute__((visibility("default")))

/* The parameters, DISCON.f90's names. */
static double DT = 0.00125;           /* s, VS_DT = PC_DT */
static double CornerFreq = 1.570796;  /* rad/s */
static double VS_CtInSp = 70.16224;   /* rad/s */
static double VS_Rgn2Sp = 91.21091;   /* rad/s */
static double VS_Rgn2K = 2.332287;    /* N m/(rad/s)^2 */
static double VS_RtGnSp = 121.6805;   /* rad/s */
static double VS_SlPc = 10.0;         /* % */
static double VS_RtPwr = 5296610.0;   /* W */
static double VS_MaxTq = 47402.91;    /* N m */
static double VS_MaxRat = 15000.0;    /* N m/s */
static double VS_Rgn3MP = 0.01745329; /* rad */
static int ConstantTorqueRgn3 = 0;    /* Jonkman 2010 section 7 (OC3-Hywind) */
static double PC_RefSpd = 122.9096;   /* rad/s */
static double PC_KK = 0.1099965;      /* rad */
static double PC_KP = 0.01882681;     /* s */
static double PC_KI = 0.008068634;    /* - */
static double PC_MinPit = 0.0;        /* rad */
static double PC_MaxPit = 1.570796;   /* rad */
static double PC_MaxRat = 0.1396263;  /* rad/s */

/* The SAVEd state. */
static double GenSpeedF, IntSpdErr, LastGenTrq, LastTime, PitCom[3];
static double VS_SySp, VS_Slope15, VS_Slope25, VS_TrGnSp;
static int Initialised = 0;

/* Copies text into avcMSG (size characters with the NUL). */
static void set_message(char* avcMSG, int size, const char* text) {
  if (size <= 0) return;
  strncpy(avcMSG, text, (size_t)size - 1);
  avcMSG[size - 1] = '\0';
}

/* Reads the INFILE; 0 when it is fine, else -1 with the message in `error`. */
static int read_infile(const char* path, char* error, size_t error_size) {
  char line[512], key[64], value[448];
  FILE* f;
  if (path[0] == '\0') return 0;
  f = fopen(path, "r");
  if (f == NULL) {
    snprintf(error, error_size, "cannot open the input file '%s'", path);
    return -1;
  }
  while (fgets(line, sizeof line, f) != NULL) {
    char* hash = strchr(line, '#');
    int n;
    if (hash != NULL) *hash = '\0';
    value[0] = '\0';
    n = sscanf(line, "%63s %447[^\n]", key, value);
    if (n < 1) continue;
    if (strcmp(key, "preset") == 0 && strncmp(value, "oc3_hywind", 10) == 0) {
      PC_KP = 0.006275604;
      PC_KI = 0.0008965149;
      ConstantTorqueRgn3 = 1;
    } else if (strcmp(key, "preset") == 0 && strncmp(value, "onshore", 7) == 0) {
      PC_KP = 0.01882681;
      PC_KI = 0.008068634;
      ConstantTorqueRgn3 = 0;
    } else if (strcmp(key, "sample_time") == 0 && sscanf(value, "%lf", &DT) == 1) {
    } else if (strcmp(key, "fail") == 0) {
      snprintf(error, error_size, "%s", value);
      fclose(f);
      return -1;
    } else {
      snprintf(error, error_size, "%s: unknown key or bad value '%s %s'", path, key, value);
      fclose(f);
      return -1;
    }
  }
  fclose(f);
  return 0;
}

EXPORT void DISCON(float* avrSWAP, int* aviFAIL, const char* accINFILE, char* avcOUTNAME, char* avcMSG) {
  const int iStatus = (int)lround(avrSWAP[0]);
  const double Time = avrSWAP[1];
  const int NumBl = (int)lround(avrSWAP[60]);
  const int MsgSize = (int)lround(avrSWAP[48]);
  const double GenSpeed = avrSWAP[19];
  double BlPitch[3];
  char message[1024] = "";
  int first = 0, k;
  (void)avcOUTNAME;
  BlPitch[0] = avrSWAP[3];
  BlPitch[1] = avrSWAP[32];
  BlPitch[2] = avrSWAP[33];
  *aviFAIL = 0;

#ifndef NO_CHECKPOINT
  if (iStatus == -8 || iStatus == -9) {
    FILE* f = fopen(accINFILE, iStatus == -8 ? "wb" : "rb");
    int done = 0;
    if (f != NULL) {
      /* Every variable a later call reads, in one order for both directions. */
      struct {
        void* data;
        size_t size;
      } fields[] = {{&GenSpeedF, sizeof GenSpeedF},
                    {&IntSpdErr, sizeof IntSpdErr},
                    {&LastGenTrq, sizeof LastGenTrq},
                    {&LastTime, sizeof LastTime},
                    {PitCom, sizeof PitCom},
                    {&VS_SySp, sizeof VS_SySp},
                    {&VS_Slope15, sizeof VS_Slope15},
                    {&VS_Slope25, sizeof VS_Slope25},
                    {&VS_TrGnSp, sizeof VS_TrGnSp},
                    {&Initialised, sizeof Initialised},
                    {&DT, sizeof DT},
                    {&PC_KP, sizeof PC_KP},
                    {&PC_KI, sizeof PC_KI},
                    {&ConstantTorqueRgn3, sizeof ConstantTorqueRgn3}};
      size_t i;
      done = 1;
      for (i = 0; i < sizeof fields / sizeof fields[0]; ++i) {
        const size_t n =
            iStatus == -8 ? fwrite(fields[i].data, fields[i].size, 1, f) : fread(fields[i].data, fields[i].size, 1, f);
        done = done && n == 1;
      }
      done = (fclose(f) == 0) && done;
    }
    if (!done) {
      *aviFAIL = -1;
      snprintf(message, sizeof message, "cannot %s the checkpoint file '%s'", iStatus == -8 ? "write" : "read",
               accINFILE);
    }
    set_message(avcMSG, MsgSize, message);
    return;
  }
#endif

  if (iStatus == 0) {
    /* Inform the user, as DISCON.f90 does (aviFAIL = 1: a message, not an error). */
    *aviFAIL = 1;
    snprintf(message, sizeof message, "Running the NREL 5 MW baseline controller of tests/tdsim/discon_baseline");
    if (read_infile(accINFILE, message, sizeof message) < 0) *aviFAIL = -1;
    VS_SySp = VS_RtGnSp / (1.0 + 0.01 * VS_SlPc);
    VS_Slope15 = (VS_Rgn2K * VS_Rgn2Sp * VS_Rgn2Sp) / (VS_Rgn2Sp - VS_CtInSp);
    VS_Slope25 = (VS_RtPwr / VS_RtGnSp) / (VS_RtGnSp - VS_SySp);
    if (VS_Rgn2K == 0.0)
      VS_TrGnSp = VS_SySp;
    else
      VS_TrGnSp = (VS_Slope25 - sqrt(VS_Slope25 * (VS_Slope25 - 4.0 * VS_Rgn2K * VS_SySp))) / (2.0 * VS_Rgn2K);
    if (*aviFAIL >= 0 && !(DT > 0.0)) {
      *aviFAIL = -1;
      snprintf(message, sizeof message, "sample_time must be greater than zero.");
    }
    /* Initial state: the filter at the measured speed, the commands at the measured pitch, the
     * integral where zero speed error holds that pitch. */
    GenSpeedF = GenSpeed;
    for (k = 0; k < 3; ++k) PitCom[k] = BlPitch[k];
    IntSpdErr = PitCom[0] / (PC_KI / (1.0 + PitCom[0] / PC_KK));
    LastTime = Time - DT;
    Initialised = 1;
    first = 1;
  }

  if (iStatus >= 0 && *aviFAIL >= 0 && Initialised) {
    double elapsed = Time - LastTime;
    if (lround(avrSWAP[9]) != 0) {
      *aviFAIL = -1;
      snprintf(message, sizeof message, "Pitch angle actuator not requested.");
    }
    /* Unused outputs (Bladed User Manual, Appendix A). */
    avrSWAP[35] = 0.0f;
    avrSWAP[40] = 0.0f;
    avrSWAP[45] = 0.0f;
    avrSWAP[47] = 0.0f;
    avrSWAP[64] = 0.0f;
    avrSWAP[71] = 0.0f;
    avrSWAP[78] = 0.0f;
    avrSWAP[79] = 0.0f;
    avrSWAP[80] = 0.0f;
    if (first) elapsed = DT;
    if (*aviFAIL >= 0 && (first || elapsed >= DT * (1.0 - 1e-6) - 4.0 * FLT_EPSILON * fabs(Time))) {
      const double alpha = exp(-elapsed * CornerFreq);
      double GenTrq, TrqRate, GK, SpdErr, PitComT;
      GenSpeedF = (1.0 - alpha) * GenSpeed + alpha * GenSpeedF;

      /* Torque, from the filtered speed and the last pitch command. */
      if (GenSpeedF >= VS_RtGnSp || PitCom[0] >= VS_Rgn3MP)
        GenTrq = ConstantTorqueRgn3 ? VS_RtPwr / PC_RefSpd : VS_RtPwr / GenSpeedF; /* region 3 */
      else if (GenSpeedF <= VS_CtInSp)
        GenTrq = 0.0; /* region 1 */
      else if (GenSpeedF < VS_Rgn2Sp)
        GenTrq = VS_Slope15 * (GenSpeedF - VS_CtInSp); /* region 1 1/2 */
      else if (GenSpeedF < VS_TrGnSp)
        GenTrq = VS_Rgn2K * GenSpeedF * GenSpeedF; /* region 2 */
      else
        GenTrq = VS_Slope25 * (GenSpeedF - VS_SySp); /* region 2 1/2 */
      GenTrq = fmin(GenTrq, VS_MaxTq);
      if (first) LastGenTrq = GenTrq;
      TrqRate = (GenTrq - LastGenTrq) / elapsed;
      TrqRate = fmin(fmax(TrqRate, -VS_MaxRat), VS_MaxRat);
      LastGenTrq = LastGenTrq + TrqRate * elapsed;

      /* Pitch: gain-scheduled PI on the filtered speed error, integral saturated at the limits. */
      GK = 1.0 / (1.0 + PitCom[0] / PC_KK);
      SpdErr = GenSpeedF - PC_RefSpd;
      IntSpdErr = IntSpdErr + SpdErr * elapsed;
      IntSpdErr = fmin(fmax(IntSpdErr, PC_MinPit / (GK * PC_KI)), PC_MaxPit / (GK * PC_KI));
      PitComT = GK * PC_KP * SpdErr + GK * PC_KI * IntSpdErr;
      PitComT = fmin(fmax(PitComT, PC_MinPit), PC_MaxPit);
      for (k = 0; k < NumBl && k < 3; ++k) {
        double PitRate = (PitComT - BlPitch[k]) / elapsed;
        PitRate = fmin(fmax(PitRate, -PC_MaxRat), PC_MaxRat);
        PitCom[k] = BlPitch[k] + PitRate * elapsed;
        PitCom[k] = fmin(fmax(PitCom[k], PC_MinPit), PC_MaxPit);
      }
      LastTime = Time;
    }
    avrSWAP[34] = 1.0f;                                         /* 35: generator contactor: main */
    avrSWAP[55] = 0.0f;                                         /* 56: torque override: 0 = yes */
    avrSWAP[46] = (float)LastGenTrq;                            /* 47: generator torque demand */
    avrSWAP[54] = 0.0f;                                         /* 55: pitch override: 0 = yes */
    for (k = 0; k < 3; ++k) avrSWAP[41 + k] = (float)PitCom[k]; /* 42-44 */
    avrSWAP[44] = (float)PitCom[0];                             /* 45: collective pitch demand */
  }
  set_message(avcMSG, MsgSize, message);
}
