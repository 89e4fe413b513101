/* TRAJECTORY: cubic position trajectories with zero velocity at both ends
 * (manual, Modulo TRAJECTORY; docs/control.md, K3-K4). */
#include "TRAJECTORY.h"
#include "SERVO.h"

typedef struct {
    enum_trajectType type;   /* free_traject or normal_traject */
    double coef[4];          /* theta = a0 + a1*t + a2*t^2 + a3*t^3 */
    word period;             /* duration in ticks */
    word time;               /* elapsed ticks */
    signed char theta_final; /* reference (final) position */
    byte control_type;       /* controller in use */
} struct_trajectory;

static struct_trajectory traject[N_SERVOS];

/* The master's request for servo i. */
typedef struct {
    signed char position;
    byte ticks;
    byte controlType;
} struct_request;

/* lowISR may write a packet between two reads: read until two agree.  A
 * packet takes 47 us or more on the bus, far longer than one pass here. */
static void readRequest(byte i, struct_request *r)
{
    do {
        r->position = actuators.servo[i].position;
        r->ticks = actuators.ticks[i];
        r->controlType = actuators.controlType;
    } while (r->position != actuators.servo[i].position || r->ticks != actuators.ticks[i] ||
             r->controlType != actuators.controlType);
}

/* The reference now: the cubic at `time`, or the final position. */
static double currentPosition(const struct_trajectory *t)
{
    double s = t->time;
    if (t->type == free_traject)
        return t->theta_final;
    return t->coef[0] + s * (t->coef[1] + s * (t->coef[2] + s * t->coef[3]));
}

static signed char roundPosition(double theta)
{
    return (signed char)(theta < 0 ? theta - 0.5 : theta + 0.5);
}

/* From the current reference p0 to p1 in T ticks with zero velocity at
 * both ends: a0 = p0, a1 = 0, a2 = 3 (p1 - p0) / T^2, a3 = -2 (p1 - p0) / T^3. */
static void calcTrajectory(struct_trajectory *t, const struct_request *r)
{
    double start = currentPosition(t);
    t->theta_final = r->position;
    t->control_type = r->controlType;
    t->time = 0;
    t->period = r->ticks;
    if (r->ticks == 0) {
        t->type = free_traject;
    } else {
        double period = r->ticks;
        double rate = (r->position - start) / period;
        t->type = normal_traject;
        t->coef[0] = start;
        t->coef[1] = 0;
        t->coef[2] = 3 * rate / period;
        t->coef[3] = -2 * rate / (period * period);
    }
}

/* One step; an ended trajectory becomes free so that it ends on
 * theta_final exactly, and a free one costs no float arithmetic. */
static signed char executeTrajectory(struct_trajectory *t)
{
    if (t->type == free_traject)
        return t->theta_final;
    t->time++;
    if (t->time >= t->period) {
        t->type = free_traject;
        return t->theta_final;
    }
    return roundPosition(currentPosition(t));
}

void initTrajectory(void)
{
    byte i;
    for (i = 0; i < N_SERVOS; i++) {
        struct_request r;
        readRequest(i, &r);
        traject[i].type = free_traject;
        traject[i].theta_final = r.position;
        traject[i].control_type = r.controlType;
        traject[i].period = 0;
        traject[i].time = 0;
        servoRequest(i, r.position);
        sensors.sysStatus.motionFin[i] = true;
    }
}

void trajectory(void)
{
    byte i;
    for (i = 0; i < N_SERVOS; i++) {
        struct_trajectory *t = &traject[i];
        struct_request r;
        readRequest(i, &r);
        if (r.position != t->theta_final || r.controlType != t->control_type)
            calcTrajectory(t, &r);
        servoRequest(i, executeTrajectory(t));
        sensors.sysStatus.motionFin[i] = t->type == free_traject;
    }
}
