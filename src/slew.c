/* slew.c -- the slew profile (16) and its derivatives (28), (29). */
#include "slew.h"
#include <gsl/gsl_math.h>

void sv_slew_eval(const sv_case *c, double theta, sv_slew_state *s)
{
    if (theta >= c->dtheta) {
        s->a = c->alpha0 + c->dalpha;
        s->da = s->dda = 0.0;
        return;
    }
    if (theta < 0.0)
        theta = 0.0;
    double w = c->dalpha / c->dtheta;          /* Dalpha/Dtheta */
    double om = 2.0 * M_PI / c->dtheta;        /* 2pi/Dtheta */
    s->a = c->alpha0 + w * (theta - sin(om * theta) / om);  /* (16) */
    s->da = w * (1.0 - cos(om * theta));                   /* (28) */
    s->dda = om * w * sin(om * theta);                     /* (28) */
}

double sv_slew_alpha_linear(const sv_case *c, double theta)
{
    return c->alpha0 + c->dalpha / c->dtheta * theta;      /* (29) */
}
