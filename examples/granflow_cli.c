/* granflow - command-line front end to granflow.h (Louge 2003 model).
 *
 *   granflow limits   --alpha-min 20.7 --alpha-max 32.8
 *   granflow hstop    --alpha-min 20.7 --alpha-max 32.8 --alpha-from 21 --alpha-to 32 --alpha-step 1
 *   granflow solve    --alpha-min 20.7 --alpha-max 32.8 --alpha 25 --h 20
 *   granflow profile  --alpha-min 20.7 --alpha-max 32.8 --alpha 25 --h 20 --n 11
 *   granflow friction --alpha-min 20.7 --alpha-max 32.8 --h 20 --ubar 10
 *   granflow fit      --data points.txt        (lines "alpha_deg h_stop")
 *
 * Angles on the command line are in degrees, lengths in grain diameters d,
 * velocities in sqrt(g d).  Output: aligned table (default), --csv, --json.
 * Exit status: 0 ok, 1 the model has no steady flow there (or an iteration
 * did not converge), 2 usage error or bad input.
 *
 * No heap allocation: fixed-size buffers with bounds checks. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define GRANFLOW_IMPLEMENTATION
#include "granflow.h"

#define CLI_PI 3.14159265358979323846
#define DEG (CLI_PI / 180.0)
#define CLI_NAN ((double)NAN) /* NAN is a float constant */
#define EXIT_NOFLOW 1
#define EXIT_USAGE 2
#define MAX_ROWS 100000L  /* hstop range rows and profile heights */
#define MAX_FIT 64        /* gf_material_fit_h_stop's limit */
#define LINE_MAX_LEN 512

enum fmt { FMT_TABLE = 0, FMT_CSV = 1, FMT_JSON = 2 };

enum cmd { CMD_LIMITS = 0, CMD_HSTOP, CMD_SOLVE, CMD_PROFILE, CMD_FRICTION, CMD_FIT, CMD_COUNT };

static const char *const cmd_names[CMD_COUNT] = {"limits",  "hstop",    "solve",
                                                 "profile", "friction", "fit"};

/* ------------------------------------------------------------------------ */
/* Options                                                                   */
/* ------------------------------------------------------------------------ */

enum opt_id {
    O_HELP,
    O_CSV,
    O_JSON,
    O_MU_E,
    O_E_EFF,
    O_ALPHA_MIN,
    O_ALPHA_MAX,
    O_A1,
    O_ALPHA,
    O_FROM,
    O_TO,
    O_STEP,
    O_H,
    O_UBAR,
    O_N,
    O_DATA,
    O_COUNT
};

enum opt_kind { K_FLAG, K_REAL, K_INT, K_STRING, K_A1 };

#define M_(c) (1u << (c))
#define M_MAT (M_(CMD_LIMITS) | M_(CMD_HSTOP) | M_(CMD_SOLVE) | M_(CMD_PROFILE) | M_(CMD_FRICTION))
#define M_ALL (M_MAT | M_(CMD_FIT))

typedef struct {
    const char *name;
    int id;
    int kind;
    unsigned cmds; /* subcommands accepting the option */
} opt_spec;

static const opt_spec opt_table[] = {
    {"--help", O_HELP, K_FLAG, M_ALL},
    {"-h", O_HELP, K_FLAG, M_ALL},
    {"--csv", O_CSV, K_FLAG, M_ALL},
    {"--json", O_JSON, K_FLAG, M_ALL},
    {"--mu-e", O_MU_E, K_REAL, M_MAT},
    {"--e-eff", O_E_EFF, K_REAL, M_MAT},
    {"--alpha-min", O_ALPHA_MIN, K_REAL, M_MAT},
    {"--alpha-max", O_ALPHA_MAX, K_REAL, M_MAT},
    {"--a1", O_A1, K_A1, M_ALL},
    {"--alpha", O_ALPHA, K_REAL, M_(CMD_HSTOP) | M_(CMD_SOLVE) | M_(CMD_PROFILE)},
    {"--alpha-from", O_FROM, K_REAL, M_(CMD_HSTOP)},
    {"--alpha-to", O_TO, K_REAL, M_(CMD_HSTOP)},
    {"--alpha-step", O_STEP, K_REAL, M_(CMD_HSTOP)},
    {"--h", O_H, K_REAL, M_(CMD_SOLVE) | M_(CMD_PROFILE) | M_(CMD_FRICTION)},
    {"--ubar", O_UBAR, K_REAL, M_(CMD_FRICTION)},
    {"--n", O_N, K_INT, M_(CMD_PROFILE)},
    {"--data", O_DATA, K_STRING, M_(CMD_FIT)},
};

typedef struct {
    int cmd;
    int fmt;
    int help;
    int have[O_COUNT];
    double val[O_COUNT];
    long n;
    const char *data;
} options;

static const char *prog = "granflow";

static void usage_error(const options *o, const char *fmt_msg, const char *a, const char *b)
{
    const char *c = (o && o->cmd >= 0) ? cmd_names[o->cmd] : NULL;
    fprintf(stderr, "%s%s%s: error: ", prog, c ? " " : "", c ? c : "");
    fprintf(stderr, fmt_msg, a ? a : "", b ? b : "");
    fprintf(stderr, "\n(see '%s%s%s --help')\n", prog, c ? " " : "", c ? c : "");
}

/* strtod with the end pointer checked; finite values only. */
static int parse_real(const char *s, double *out)
{
    char *end = NULL;
    double v;
    if (s == NULL || *s == '\0')
        return 0;
    errno = 0;
    v = strtod(s, &end);
    if (end == s || *end != '\0')
        return 0;
    if (!isfinite(v))
        return 0;
    if (errno == ERANGE && fabs(v) > 1.0)
        return 0; /* overflow */
    *out = v;
    return 1;
}

static int parse_long(const char *s, long *out)
{
    char *end = NULL;
    long v;
    if (s == NULL || *s == '\0')
        return 0;
    errno = 0;
    v = strtol(s, &end, 10);
    if (end == s || *end != '\0' || errno == ERANGE)
        return 0;
    *out = v;
    return 1;
}

static int parse_options(int argc, char **argv, int first, options *o)
{
    int i;
    for (i = first; i < argc; ++i) {
        const char *arg = argv[i];
        const char *value = NULL;
        char name[64];
        size_t len;
        const char *eq;
        size_t k, found = (size_t)-1;
        const opt_spec *sp;
        eq = strchr(arg, '=');
        len = eq ? (size_t)(eq - arg) : strlen(arg);
        if (arg[0] != '-' || len == 0 || len >= sizeof name) {
            usage_error(o, "unexpected argument '%s'", arg, NULL);
            return 0;
        }
        memcpy(name, arg, len);
        name[len] = '\0';
        for (k = 0; k < sizeof opt_table / sizeof opt_table[0]; ++k)
            if (strcmp(opt_table[k].name, name) == 0 &&
                (opt_table[k].cmds & M_((unsigned)o->cmd)) != 0) {
                found = k;
                break;
            }
        if (found == (size_t)-1) {
            usage_error(o, "unknown option '%s'", name, NULL);
            return 0;
        }
        sp = &opt_table[found];
        if (sp->kind == K_FLAG) {
            if (eq) {
                usage_error(o, "option '%s' takes no value", name, NULL);
                return 0;
            }
        } else if (eq) {
            value = eq + 1;
        } else if (i + 1 < argc && !(argv[i + 1][0] == '-' && argv[i + 1][1] == '-')) {
            value = argv[++i];
        } else {
            usage_error(o, "option '%s' requires a value", name, NULL);
            return 0;
        }
        if (o->have[sp->id] && sp->kind != K_FLAG) {
            usage_error(o, "option '%s' given twice", name, NULL);
            return 0;
        }
        o->have[sp->id] = 1;
        switch (sp->kind) {
        case K_FLAG:
            if (sp->id == O_HELP)
                o->help = 1;
            else if (sp->id == O_CSV)
                o->fmt = FMT_CSV;
            else if (sp->id == O_JSON)
                o->fmt = FMT_JSON;
            break;
        case K_A1:
            if (strcmp(value, "theory") == 0) {
                o->val[sp->id] = GF_A1_THEORY;
                break;
            }
            /* fall through */
        case K_REAL:
            if (!parse_real(value, &o->val[sp->id])) {
                usage_error(o, "option '%s' needs a finite number, got '%s'", name, value);
                return 0;
            }
            break;
        case K_INT:
            if (!parse_long(value, &o->n)) {
                usage_error(o, "option '%s' needs an integer, got '%s'", name, value);
                return 0;
            }
            break;
        case K_STRING:
            if (*value == '\0') {
                usage_error(o, "option '%s' needs a non-empty value", name, NULL);
                return 0;
            }
            o->data = value;
            break;
        default:
            break;
        }
    }
    if (o->have[O_CSV] && o->have[O_JSON]) {
        usage_error(o, "--csv and --json are exclusive", NULL, NULL);
        return 0;
    }
    return 1;
}

/* ------------------------------------------------------------------------ */
/* Validation                                                                */
/* ------------------------------------------------------------------------ */

static void fmt_num(char *buf, size_t size, double v)
{
    snprintf(buf, size, "%.10g", v);
}

static int angle_ok(const options *o, const char *name, double deg)
{
    char b[40];
    if (!(deg > 0.0 && deg < 90.0)) {
        fmt_num(b, sizeof b, deg);
        usage_error(o, "%s = %s deg is out of range: angles must lie in (0, 90) degrees", name, b);
        return 0;
    }
    return 1;
}

static int get_material(const options *o, gf_material *m)
{
    int by_props = o->have[O_MU_E] || o->have[O_E_EFF];
    int by_limits = o->have[O_ALPHA_MIN] || o->have[O_ALPHA_MAX];
    double a1 = o->have[O_A1] ? o->val[O_A1] : GF_A1_THEORY;
    if (!(a1 > 0.0)) {
        usage_error(o, "--a1 must be positive (or 'theory')", NULL, NULL);
        return 0;
    }
    if (by_props && by_limits) {
        usage_error(o, "give the material either as --mu-e/--e-eff or as --alpha-min/--alpha-max, not both",
                    NULL, NULL);
        return 0;
    }
    if (by_props) {
        if (!o->have[O_MU_E] || !o->have[O_E_EFF]) {
            usage_error(o, "--mu-e and --e-eff must be given together", NULL, NULL);
            return 0;
        }
        m->mu_e = o->val[O_MU_E];
        m->e_eff = o->val[O_E_EFF];
        m->a1 = a1;
        if (gf_material_check(m) != GF_OK) {
            usage_error(o,
                        "invalid material: need mu_E > 0, 0 < e_eff < 1, a1 > 0 and "
                        "2 mu_E < sqrt(a1 a3)%s%s",
                        NULL, NULL);
            return 0;
        }
        return 1;
    }
    if (by_limits) {
        if (!o->have[O_ALPHA_MIN] || !o->have[O_ALPHA_MAX]) {
            usage_error(o, "--alpha-min and --alpha-max must be given together", NULL, NULL);
            return 0;
        }
        if (!angle_ok(o, "--alpha-min", o->val[O_ALPHA_MIN]) ||
            !angle_ok(o, "--alpha-max", o->val[O_ALPHA_MAX]))
            return 0;
        if (!(o->val[O_ALPHA_MIN] < o->val[O_ALPHA_MAX])) {
            usage_error(o, "--alpha-min must be smaller than --alpha-max", NULL, NULL);
            return 0;
        }
        if (gf_material_from_limits(o->val[O_ALPHA_MIN] * DEG, o->val[O_ALPHA_MAX] * DEG, a1, m) !=
            GF_OK) {
            usage_error(o, "invalid material: no (mu_E, e_eff) with these limiting angles and a1"
                           " (e_eff would fall outside (0, 1))%s%s",
                        NULL, NULL);
            return 0;
        }
        return 1;
    }
    usage_error(o, "missing material: give --mu-e X --e-eff Y or --alpha-min A --alpha-max B", NULL,
                NULL);
    return 0;
}

static int need_real(const options *o, int id, const char *name)
{
    if (!o->have[id]) {
        usage_error(o, "missing required option '%s'", name, NULL);
        return 0;
    }
    return 1;
}

static int get_alpha(const options *o, double *deg)
{
    if (!need_real(o, O_ALPHA, "--alpha") || !angle_ok(o, "--alpha", o->val[O_ALPHA]))
        return 0;
    *deg = o->val[O_ALPHA];
    return 1;
}

static int get_depth(const options *o, double *h)
{
    char b[40];
    if (!need_real(o, O_H, "--h"))
        return 0;
    if (!(o->val[O_H] > 0.0)) {
        fmt_num(b, sizeof b, o->val[O_H]);
        usage_error(o, "--h = %s: the depth must be positive (grain diameters)", b, NULL);
        return 0;
    }
    *h = o->val[O_H];
    return 1;
}

/* ------------------------------------------------------------------------ */
/* Output helpers                                                            */
/* ------------------------------------------------------------------------ */

static const char *status_word(int st)
{
    switch (st) {
    case GF_OK: return "success";
    case GF_EINVAL: return "invalid";
    case GF_ESTOPS: return "stops";
    case GF_EACCEL: return "accelerates";
    case GF_ESHALLOW: return "shallow";
    case GF_ENOCONV: return "noconv";
    default: return "unknown";
    }
}

/* A number for the given format; "-" (table, CSV) or null (JSON) when not finite. */
static void put_num(int fmt, double v)
{
    if (!isfinite(v))
        fputs(fmt == FMT_JSON ? "null" : "-", stdout);
    else if (fmt == FMT_TABLE)
        printf("%.6g", v);
    else
        printf("%.17g", v);
}

/* A JSON string literal with the needed escapes. */
static void put_json_str(const char *s)
{
    putchar('"');
    for (; *s; ++s) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\')
            printf("\\%c", c);
        else if (c < 0x20)
            printf("\\u%04x", (unsigned)c);
        else
            putchar(c);
    }
    putchar('"');
}

static void put_cell(double v)
{
    char b[48];
    if (!isfinite(v))
        snprintf(b, sizeof b, "-");
    else
        snprintf(b, sizeof b, "%.6g", v);
    printf(" %14s", b);
}

typedef struct {
    const char *name;
    double value;
} kv;

/* Key/value records: a two-column table, one CSV row, or JSON members. */
static void put_kv_table(const kv *r, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        printf("%-20s ", r[i].name);
        put_num(FMT_TABLE, r[i].value);
        putchar('\n');
    }
}

static void put_kv_csv(const kv *r, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i)
        printf("%s%s", i ? "," : "", r[i].name);
    putchar('\n');
    for (i = 0; i < n; ++i) {
        if (i)
            putchar(',');
        put_num(FMT_CSV, r[i].value);
    }
    putchar('\n');
}

static void put_kv_json(const kv *r, size_t n)
{
    size_t i;
    putchar('{');
    for (i = 0; i < n; ++i) {
        printf("%s\"%s\":", i ? "," : "", r[i].name);
        put_num(FMT_JSON, r[i].value);
    }
    putchar('}');
}

static void put_material_json(const gf_material *m)
{
    gf_limits lim;
    gf_flow_limits(m, &lim);
    printf("\"material\":{\"mu_e\":");
    put_num(FMT_JSON, m->mu_e);
    printf(",\"e_eff\":");
    put_num(FMT_JSON, m->e_eff);
    printf(",\"a1\":");
    put_num(FMT_JSON, m->a1);
    printf(",\"alpha_min_deg\":");
    put_num(FMT_JSON, lim.alpha_min / DEG);
    printf(",\"alpha_max_deg\":");
    put_num(FMT_JSON, lim.alpha_max / DEG);
    printf("}");
}

static void put_material_table(const gf_material *m)
{
    gf_limits lim;
    gf_flow_limits(m, &lim);
    printf("# material: mu_E = %.6g, e_eff = %.6g, a1 = %.6g (alpha_min = %.6g deg, alpha_max = "
           "%.6g deg)\n",
           m->mu_e, m->e_eff, m->a1, lim.alpha_min / DEG, lim.alpha_max / DEG);
}

/* Explains a non-OK model status on stderr; returns the exit status. */
static int report_model_status(const char *cmd, int st, const gf_material *m, double alpha_deg,
                               double h, const gf_flow *f)
{
    gf_limits lim;
    gf_flow_limits(m, &lim);
    fprintf(stderr, "%s %s: %s (%s)\n", prog, cmd, gf_strerror(st),
            status_word(st));
    switch (st) {
    case GF_ESTOPS:
        if (alpha_deg <= lim.alpha_min / DEG || f == NULL || !isfinite(f->h_stop))
            fprintf(stderr, "  regime: alpha = %.6g deg <= alpha_min = %.6g deg: the flow stops at any depth\n",
                    alpha_deg, lim.alpha_min / DEG);
        else
            fprintf(stderr, "  regime: h = %.6g <= h_stop(alpha) = %.6g: the flow stops\n", h,
                    f->h_stop);
        break;
    case GF_EACCEL:
        fprintf(stderr, "  regime: alpha = %.6g deg >= alpha_max = %.6g deg: the flow accelerates\n",
                alpha_deg, lim.alpha_max / DEG);
        break;
    case GF_ESHALLOW:
        if (f != NULL)
            fprintf(stderr,
                    "  regime: h = %.6g <= h_min = %.6g (h_stop = %.6g): no three-layer flow\n", h,
                    f->h_min, f->h_stop);
        else
            fprintf(stderr, "  regime: too shallow for a three-layer flow\n");
        break;
    case GF_ENOCONV:
        fprintf(stderr, "  regime: an internal iteration did not converge\n");
        break;
    default:
        break;
    }
    return st == GF_EINVAL ? EXIT_USAGE : EXIT_NOFLOW;
}

/* ------------------------------------------------------------------------ */
/* Help                                                                      */
/* ------------------------------------------------------------------------ */

static const char help_material[] =
    "Material (required, one of):\n"
    "  --mu-e X --e-eff Y          internal friction mu_E > 0, effective restitution 0 < e_eff < 1\n"
    "  --alpha-min A --alpha-max B limiting angles in degrees, 0 < A < B < 90 (Eqs. 52-53)\n"
    "  --a1 V|theory               shear-stress constant a1 (default theory, 1.1390305...)\n";

static const char help_common[] =
    "Output:\n"
    "  --csv                       header line + rows\n"
    "  --json                      one JSON object (numbers %.17g, null where undefined)\n"
    "  --help, -h                  this help\n"
    "Units: angles in degrees, lengths in grain diameters d, velocities in sqrt(g d).\n"
    "Exit status: 0 ok, 1 no steady flow (or no convergence), 2 usage error or bad input.\n";

static void print_help(int cmd)
{
    switch (cmd) {
    case CMD_LIMITS:
        printf("Usage: granflow limits MATERIAL [--csv|--json]\n"
               "Limiting angles alpha_min, alpha_max, alpha_max_basal (Eqs. 24, 26, 47) and the\n"
               "material parameters.\n\n");
        break;
    case CMD_HSTOP:
        printf("Usage: granflow hstop MATERIAL (--alpha DEG | --alpha-from A --alpha-to B --alpha-step S)\n"
               "                      [--csv|--json]\n"
               "Basal-flow height h_stop(alpha) (Eq. 46) in grain diameters.  A single --alpha\n"
               "exits 1 where no basal flow exists; a range prints '-' (null) and the status.\n\n");
        break;
    case CMD_SOLVE:
        printf("Usage: granflow solve MATERIAL --alpha DEG --h H [--csv|--json]\n"
               "The steady, fully developed flow of depth H at angle DEG: layer constants,\n"
               "h_stop, h_min, b, ell, velocities, flow rate (gf_flow_solve).\n\n");
        break;
    case CMD_PROFILE:
        printf("Usage: granflow profile MATERIAL --alpha DEG --h H [--n N] [--csv|--json]\n"
               "u, w, nu, nu_smooth, eta and the layer at N (default 11, 2..%ld) equally spaced\n"
               "heights z from 0 to H (gf_flow_at).\n\n",
               MAX_ROWS);
        break;
    case CMD_FRICTION:
        printf("Usage: granflow friction MATERIAL --h H --ubar U [--csv|--json]\n"
               "Basal friction coefficient mu_b = tan(alpha) of the steady flow of depth H and\n"
               "mean velocity U >= 0 (gf_friction); regime 'model' or 'extension'.\n\n");
        break;
    case CMD_FIT:
        printf("Usage: granflow fit --data FILE|- [--a1 V|theory] [--csv|--json]\n"
               "Least-squares fit of (mu_E, e_eff) to measured basal-flow heights: FILE holds\n"
               "lines 'alpha_deg h_stop' (2..%d points; blank lines and '#' comments ignored);\n"
               "'-' reads stdin.  Prints mu_E, e_eff, a1, rms of ln h residuals, limiting angles.\n\n",
               MAX_FIT);
        break;
    default:
        printf("Usage: granflow COMMAND [OPTIONS]\n"
               "Steady dense granular flows down bumpy inclines (Louge, Phys. Rev. E 67, 061303,\n"
               "2003), granflow.h %s.\n\n"
               "Commands:\n"
               "  limits     limiting angles of a material\n"
               "  hstop      basal-flow height h_stop(alpha), one angle or a range\n"
               "  solve      the flow of depth h at angle alpha\n"
               "  profile    u, w, nu through the three layers\n"
               "  friction   basal friction coefficient mu_b(h, ubar)\n"
               "  fit        fit mu_E, e_eff to measured (alpha, h_stop) pairs\n\n"
               "'granflow COMMAND --help' describes each command.\n\n",
               GRANFLOW_VERSION_STRING);
        fputs(help_material, stdout);
        fputs(help_common, stdout);
        return;
    }
    if (cmd != CMD_FIT)
        fputs(help_material, stdout);
    else
        printf("Options:\n  --a1 V|theory               a1 held fixed in the fit (default theory)\n");
    fputs(help_common, stdout);
}

/* ------------------------------------------------------------------------ */
/* Commands                                                                  */
/* ------------------------------------------------------------------------ */

static int cmd_limits(const options *o)
{
    gf_material m;
    gf_limits lim;
    kv r[6];
    if (!get_material(o, &m))
        return EXIT_USAGE;
    if (gf_flow_limits(&m, &lim) != GF_OK) {
        usage_error(o, "invalid material%s%s", NULL, NULL);
        return EXIT_USAGE;
    }
    r[0].name = "alpha_min_deg";       r[0].value = lim.alpha_min / DEG;
    r[1].name = "alpha_max_deg";       r[1].value = lim.alpha_max / DEG;
    r[2].name = "alpha_max_basal_deg"; r[2].value = lim.alpha_max_basal / DEG;
    r[3].name = "mu_e";                r[3].value = m.mu_e;
    r[4].name = "e_eff";               r[4].value = m.e_eff;
    r[5].name = "a1";                  r[5].value = m.a1;
    if (o->fmt == FMT_TABLE) {
        put_kv_table(r, 6);
    } else if (o->fmt == FMT_CSV) {
        put_kv_csv(r, 6);
    } else {
        printf("{\"command\":\"limits\",\"status\":\"success\",\"fields\":");
        put_kv_json(r, 6);
        printf("}\n");
    }
    return 0;
}

static int cmd_hstop(const options *o)
{
    gf_material m;
    double from, to, step;
    long count, i;
    int single = o->have[O_ALPHA];
    int worst = GF_OK;
    if (!get_material(o, &m))
        return EXIT_USAGE;
    if (single) {
        if (o->have[O_FROM] || o->have[O_TO] || o->have[O_STEP]) {
            usage_error(o, "give either --alpha or --alpha-from/--alpha-to/--alpha-step", NULL, NULL);
            return EXIT_USAGE;
        }
        if (!get_alpha(o, &from))
            return EXIT_USAGE;
        to = from;
        step = 1.0;
        count = 1;
    } else {
        if (!o->have[O_FROM] || !o->have[O_TO]) {
            usage_error(o, "need --alpha DEG or --alpha-from A --alpha-to B [--alpha-step S]", NULL,
                        NULL);
            return EXIT_USAGE;
        }
        from = o->val[O_FROM];
        to = o->val[O_TO];
        step = o->have[O_STEP] ? o->val[O_STEP] : 1.0;
        if (!angle_ok(o, "--alpha-from", from) || !angle_ok(o, "--alpha-to", to))
            return EXIT_USAGE;
        if (!(to >= from)) {
            usage_error(o, "--alpha-to must not be smaller than --alpha-from", NULL, NULL);
            return EXIT_USAGE;
        }
        if (!(step > 0.0)) {
            usage_error(o, "--alpha-step must be positive", NULL, NULL);
            return EXIT_USAGE;
        }
        if ((to - from) / step + 1.0 > (double)MAX_ROWS) {
            usage_error(o, "too many rows (at most 100000): use a larger --alpha-step", NULL, NULL);
            return EXIT_USAGE;
        }
        count = (long)floor((to - from) / step * (1.0 + 1e-12) + 1e-9) + 1;
    }
    if (o->fmt == FMT_TABLE) {
        put_material_table(&m);
        printf("%14s %14s  %s\n", "alpha_deg", "h_stop", "status");
    } else if (o->fmt == FMT_CSV) {
        printf("alpha_deg,h_stop,status\n");
    } else {
        printf("{\"command\":\"hstop\",\"status\":");
    }
    /* JSON: the overall status is only known after the rows, so the rows
     * are computed twice (cheap: closed form). */
    if (o->fmt == FMT_JSON) {
        for (i = 0; i < count; ++i) {
            double a = (i == count - 1 && !single) ? fmin(from + (double)i * step, to)
                                                   : from + (double)i * step;
            double hs;
            int st = gf_h_stop(&m, a * DEG, &hs);
            if (st != GF_OK && worst == GF_OK)
                worst = st;
        }
        printf("\"%s\",", single ? status_word(worst) : "success");
        put_material_json(&m);
        printf(",\"rows\":[");
    }
    worst = GF_OK;
    for (i = 0; i < count; ++i) {
        double a = from + (double)i * step;
        double hs;
        int st;
        if (a > to)
            a = to;
        st = gf_h_stop(&m, a * DEG, &hs);
        if (st != GF_OK && worst == GF_OK)
            worst = st;
        if (st != GF_OK)
            hs = CLI_NAN; /* +inf for ESTOPS: printed as "-" / null */
        if (o->fmt == FMT_TABLE) {
            put_cell(a);
            put_cell(hs);
            printf("  %s\n", status_word(st));
        } else if (o->fmt == FMT_CSV) {
            put_num(FMT_CSV, a);
            putchar(',');
            put_num(FMT_CSV, hs);
            printf(",%s\n", status_word(st));
        } else {
            printf("%s{\"alpha_deg\":", i ? "," : "");
            put_num(FMT_JSON, a);
            printf(",\"h_stop\":");
            put_num(FMT_JSON, hs);
            printf(",\"status\":\"%s\"}", status_word(st));
        }
    }
    if (o->fmt == FMT_JSON)
        printf("]}\n");
    if (worst == GF_EINVAL)
        return EXIT_USAGE;
    if (single && worst != GF_OK) {
        gf_limits lim;
        gf_flow_limits(&m, &lim);
        fprintf(stderr, "%s hstop: %s (%s)\n", prog, gf_strerror(worst),
                status_word(worst));
        if (worst == GF_ESTOPS)
            fprintf(stderr, "  regime: alpha = %.6g deg <= alpha_min = %.6g deg: the flow stops at any depth\n",
                    from, lim.alpha_min / DEG);
        else if (worst == GF_EACCEL)
            fprintf(stderr, "  regime: alpha = %.6g deg > alpha_max_basal = %.6g deg: no basal flow\n",
                    from, lim.alpha_max_basal / DEG);
        return EXIT_NOFLOW;
    }
    return 0;
}

static size_t flow_fields(const gf_flow *f, kv *r)
{
    size_t n = 0;
#define F_(nm, v) (r[n].name = (nm), r[n].value = (v), ++n)
    F_("alpha_deg", f->alpha / DEG);
    F_("h", f->h);
    F_("eta_core", f->eta_core);
    F_("xi_core", f->xi_core);
    F_("nu_core", f->nu_core);
    F_("k", f->k);
    F_("ell", f->ell);
    F_("m", f->m);
    F_("eta_b", f->eta_b);
    F_("xi_b", f->xi_b);
    F_("h_stop", f->h_stop);
    F_("h_min", f->h_min);
    F_("b", f->b);
    F_("u_b", f->u_b);
    F_("u_ell", f->u_ell);
    F_("u_surface", f->u_surface);
    F_("ubar", f->ubar);
    F_("ubar_ratio", f->ubar_ratio);
    F_("beta", f->beta);
    F_("flow_rate", f->flow_rate);
    F_("flux_error_surface", f->flux_error_surface);
    F_("flux_error_basal", f->flux_error_basal);
#undef F_
    return n;
}

static int cmd_solve(const options *o)
{
    gf_material m;
    gf_flow f;
    double alpha, h;
    kv r[32];
    size_t n;
    int st;
    if (!get_material(o, &m) || !get_alpha(o, &alpha) || !get_depth(o, &h))
        return EXIT_USAGE;
    st = gf_flow_solve(&m, alpha * DEG, h, &f);
    n = flow_fields(&f, r);
    r[0].value = alpha; /* the angle as given, not its round trip through radians */
    if (st != GF_OK) {
        if (o->fmt == FMT_JSON) {
            printf("{\"command\":\"solve\",\"status\":\"%s\",\"message\":", status_word(st));
            put_json_str(gf_strerror(st));
            putchar(',');
            put_material_json(&m);
            printf(",\"alpha_deg\":");
            put_num(FMT_JSON, alpha);
            printf(",\"h\":");
            put_num(FMT_JSON, h);
            printf(",\"fields\":");
            put_kv_json(r, n);
            printf("}\n");
        }
        return report_model_status("solve", st, &m, alpha, h, &f);
    }
    if (o->fmt == FMT_TABLE) {
        put_material_table(&m);
        put_kv_table(r, n);
    } else if (o->fmt == FMT_CSV) {
        put_kv_csv(r, n);
    } else {
        printf("{\"command\":\"solve\",\"status\":\"success\",");
        put_material_json(&m);
        printf(",\"alpha_deg\":");
        put_num(FMT_JSON, alpha);
        printf(",\"h\":");
        put_num(FMT_JSON, h);
        printf(",\"fields\":");
        put_kv_json(r, n);
        printf("}\n");
    }
    return 0;
}

static const char *layer_name(int layer)
{
    switch (layer) {
    case GF_LAYER_BASAL: return "basal";
    case GF_LAYER_CORE: return "core";
    case GF_LAYER_SURFACE: return "surface";
    default: return "unknown";
    }
}

static int cmd_profile(const options *o)
{
    gf_material m;
    gf_flow f;
    double alpha, h;
    long n = 11, i;
    int st;
    if (!get_material(o, &m) || !get_alpha(o, &alpha) || !get_depth(o, &h))
        return EXIT_USAGE;
    if (o->have[O_N]) {
        n = o->n;
        if (n < 2 || n > MAX_ROWS) {
            usage_error(o, "--n must be an integer in [2, 100000]", NULL, NULL);
            return EXIT_USAGE;
        }
    }
    st = gf_flow_solve(&m, alpha * DEG, h, &f);
    if (st != GF_OK) {
        if (o->fmt == FMT_JSON)
        {
            printf("{\"command\":\"profile\",\"status\":\"%s\",\"message\":", status_word(st));
            put_json_str(gf_strerror(st));
            printf(",\"rows\":[]}\n");
        }
        return report_model_status("profile", st, &m, alpha, h, &f);
    }
    if (o->fmt == FMT_TABLE) {
        put_material_table(&m);
        printf("# alpha = %.6g deg, h = %.6g: basal layer 0 <= z <= b = %.6g, surface layer above "
               "h - ell = %.6g\n",
               alpha, h, f.b, h - f.ell);
        printf("%14s %14s %14s %14s %14s %14s  %s\n", "z", "u", "w", "nu", "nu_smooth", "eta",
               "layer");
    } else if (o->fmt == FMT_CSV) {
        printf("z,u,w,nu,nu_smooth,eta,layer\n");
    } else {
        printf("{\"command\":\"profile\",\"status\":\"success\",");
        put_material_json(&m);
        printf(",\"alpha_deg\":");
        put_num(FMT_JSON, alpha);
        printf(",\"h\":");
        put_num(FMT_JSON, h);
        printf(",\"b\":");
        put_num(FMT_JSON, f.b);
        printf(",\"h_minus_ell\":");
        put_num(FMT_JSON, h - f.ell);
        printf(",\"rows\":[");
    }
    for (i = 0; i < n; ++i) {
        gf_point p;
        double z = (i == n - 1) ? h : h * (double)i / (double)(n - 1);
        int sp = gf_flow_at(&f, z, &p);
        if (sp != GF_OK) {
            if (o->fmt == FMT_JSON)
                printf("]}\n");
            fprintf(stderr, "%s profile: gf_flow_at(z = %.6g): %s\n", prog, z, gf_strerror(sp));
            return EXIT_NOFLOW;
        }
        if (o->fmt == FMT_TABLE) {
            put_cell(p.z);
            put_cell(p.u);
            put_cell(p.w);
            put_cell(p.nu);
            put_cell(p.nu_smooth);
            put_cell(p.eta);
            printf("  %s\n", layer_name(p.layer));
        } else if (o->fmt == FMT_CSV) {
            double v[6];
            int j;
            v[0] = p.z; v[1] = p.u; v[2] = p.w; v[3] = p.nu; v[4] = p.nu_smooth; v[5] = p.eta;
            for (j = 0; j < 6; ++j) {
                put_num(FMT_CSV, v[j]);
                putchar(',');
            }
            printf("%s\n", layer_name(p.layer));
        } else {
            printf("%s{\"z\":", i ? "," : "");
            put_num(FMT_JSON, p.z);
            printf(",\"u\":");
            put_num(FMT_JSON, p.u);
            printf(",\"w\":");
            put_num(FMT_JSON, p.w);
            printf(",\"nu\":");
            put_num(FMT_JSON, p.nu);
            printf(",\"nu_smooth\":");
            put_num(FMT_JSON, p.nu_smooth);
            printf(",\"eta\":");
            put_num(FMT_JSON, p.eta);
            printf(",\"layer\":\"%s\"}", layer_name(p.layer));
        }
    }
    if (o->fmt == FMT_JSON)
        printf("]}\n");
    return 0;
}

static int cmd_friction(const options *o)
{
    gf_material m;
    double h, ubar, mu_b, alpha;
    kv r[4];
    int st, sa;
    const char *regime;
    char b[40];
    if (!get_material(o, &m) || !get_depth(o, &h) || !need_real(o, O_UBAR, "--ubar"))
        return EXIT_USAGE;
    ubar = o->val[O_UBAR];
    if (!(ubar >= 0.0)) {
        fmt_num(b, sizeof b, ubar);
        usage_error(o, "--ubar = %s: the mean velocity must be >= 0", b, NULL);
        return EXIT_USAGE;
    }
    st = gf_friction(&m, h, ubar, &mu_b);
    if (st != GF_OK)
        return report_model_status("friction", st, &m, CLI_NAN, h, NULL);
    sa = gf_alpha_from_flow(&m, h, ubar, &alpha);
    regime = sa == GF_OK ? "model" : "extension";
    r[0].name = "h";         r[0].value = h;
    r[1].name = "ubar";      r[1].value = ubar;
    r[2].name = "mu_b";      r[2].value = mu_b;
    r[3].name = "alpha_deg"; r[3].value = atan(mu_b) / DEG;
    if (o->fmt == FMT_TABLE) {
        put_material_table(&m);
        put_kv_table(r, 4);
        printf("%-20s %s\n", "regime", regime);
    } else if (o->fmt == FMT_CSV) {
        printf("h,ubar,mu_b,alpha_deg,regime\n");
        put_num(FMT_CSV, h);
        putchar(',');
        put_num(FMT_CSV, ubar);
        putchar(',');
        put_num(FMT_CSV, mu_b);
        putchar(',');
        put_num(FMT_CSV, atan(mu_b) / DEG);
        printf(",%s\n", regime);
    } else {
        printf("{\"command\":\"friction\",\"status\":\"success\",\"regime\":\"%s\",", regime);
        put_material_json(&m);
        printf(",\"fields\":");
        put_kv_json(r, 4);
        printf("}\n");
    }
    return 0;
}

/* Reads "alpha_deg h_stop" lines into fixed arrays; 0 on error (reported). */
static int read_fit_data(const options *o, FILE *in, const char *name, double *alpha,
                         double *hs, int *n)
{
    char line[LINE_MAX_LEN];
    long lineno = 0;
    *n = 0;
    while (fgets(line, sizeof line, in) != NULL) {
        char *p = line, *end;
        double a, h;
        size_t len = strlen(line);
        ++lineno;
        /* fgets stops at a newline; a line that does not end in one before
           EOF was cut: too long, or holding a NUL byte (strlen stops there;
           /dev/zero would otherwise loop for ever on empty lines) */
        if ((len == 0 || line[len - 1] != '\n') && !feof(in)) {
            fprintf(stderr, "%s fit: error: %s:%ld: line too long (max %d characters) or holding a NUL byte\n",
                    prog, name, lineno, LINE_MAX_LEN - 2);
            return 0;
        }
        while (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n')
            ++p;
        if (*p == '\0' || *p == '#')
            continue;
        errno = 0;
        a = strtod(p, &end);
        if (end == p || !(*end == ' ' || *end == '\t' || *end == ',')) {
            fprintf(stderr, "%s fit: error: %s:%ld: expected 'alpha_deg h_stop'\n", prog, name,
                    lineno);
            return 0;
        }
        p = end;
        while (*p == ' ' || *p == '\t' || *p == ',')
            ++p;
        h = strtod(p, &end);
        if (end == p) {
            fprintf(stderr, "%s fit: error: %s:%ld: expected 'alpha_deg h_stop'\n", prog, name,
                    lineno);
            return 0;
        }
        p = end;
        while (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n')
            ++p;
        if (*p != '\0' && *p != '#') {
            fprintf(stderr, "%s fit: error: %s:%ld: trailing text after two numbers\n", prog, name,
                    lineno);
            return 0;
        }
        if (!isfinite(a) || !isfinite(h) || !(a > 0.0 && a < 90.0) || !(h > 0.0)) {
            fprintf(stderr,
                    "%s fit: error: %s:%ld: need 0 < alpha_deg < 90 and h_stop > 0, finite\n",
                    prog, name, lineno);
            return 0;
        }
        if (*n >= MAX_FIT) {
            fprintf(stderr, "%s fit: error: %s: more than %d points\n", prog, name, MAX_FIT);
            return 0;
        }
        alpha[*n] = a * DEG;
        hs[*n] = h;
        ++*n;
    }
    if (ferror(in)) {
        fprintf(stderr, "%s fit: error: %s: read error\n", prog, name);
        return 0;
    }
    if (*n < 2) {
        fprintf(stderr, "%s fit: error: %s: need at least 2 points, got %d\n", prog, name, *n);
        return 0;
    }
    (void)o;
    return 1;
}

static int cmd_fit(const options *o)
{
    double alpha[MAX_FIT], hs[MAX_FIT];
    double a1 = o->have[O_A1] ? o->val[O_A1] : GF_A1_THEORY;
    double rms = CLI_NAN;
    gf_material m;
    gf_limits lim;
    kv r[6];
    FILE *in;
    int n = 0, ok, st;
    const char *name;
    if (!o->data) {
        usage_error(o, "missing required option '--data FILE' (or '--data -' for stdin)", NULL, NULL);
        return EXIT_USAGE;
    }
    if (!(a1 > 0.0)) {
        usage_error(o, "--a1 must be positive (or 'theory')", NULL, NULL);
        return EXIT_USAGE;
    }
    if (strcmp(o->data, "-") == 0) {
        in = stdin;
        name = "<stdin>";
    } else {
        in = fopen(o->data, "r");
        name = o->data;
        if (!in) {
            fprintf(stderr, "%s fit: error: cannot open '%s': %s\n", prog, o->data, strerror(errno));
            return EXIT_USAGE;
        }
    }
    ok = read_fit_data(o, in, name, alpha, hs, &n);
    if (in != stdin)
        fclose(in);
    if (!ok)
        return EXIT_USAGE;
    st = gf_material_fit_h_stop(alpha, hs, n, a1, &m, &rms);
    if (st == GF_EINVAL) {
        fprintf(stderr, "%s fit: error: %s\n", prog, gf_strerror(st));
        return EXIT_USAGE;
    }
    if (gf_flow_limits(&m, &lim) != GF_OK) {
        lim.alpha_min = lim.alpha_max = CLI_NAN;
    }
    r[0].name = "mu_e";          r[0].value = m.mu_e;
    r[1].name = "e_eff";         r[1].value = m.e_eff;
    r[2].name = "a1";            r[2].value = m.a1;
    r[3].name = "rms";           r[3].value = rms;
    r[4].name = "alpha_min_deg"; r[4].value = lim.alpha_min / DEG;
    r[5].name = "alpha_max_deg"; r[5].value = lim.alpha_max / DEG;
    if (o->fmt == FMT_TABLE) {
        printf("# fit of %d points from %s\n", n, name);
        put_kv_table(r, 6);
    } else if (o->fmt == FMT_CSV) {
        put_kv_csv(r, 6);
    } else {
        printf("{\"command\":\"fit\",\"status\":\"%s\",\"points\":%d,\"fields\":", status_word(st), n);
        put_kv_json(r, 6);
        printf("}\n");
    }
    if (st != GF_OK) {
        fprintf(stderr, "%s fit: %s (%s): the values above are the best material found\n", prog,
                gf_strerror(st), status_word(st));
        return EXIT_NOFLOW;
    }
    return 0;
}

/* ------------------------------------------------------------------------ */

int main(int argc, char **argv)
{
    options o; /* reset on every call, so main can be called again (fuzz/fuzz_cli.c) */
    int c;
    memset(&o, 0, sizeof o);
    o.cmd = -1;
    if (argc < 2) {
        print_help(-1);
        fprintf(stderr, "%s: error: missing command\n", prog);
        return EXIT_USAGE;
    }
    if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0 ||
        strcmp(argv[1], "help") == 0) {
        if (argc > 2 && strcmp(argv[1], "help") == 0) {
            for (c = 0; c < CMD_COUNT; ++c)
                if (strcmp(argv[2], cmd_names[c]) == 0) {
                    print_help(c);
                    return 0;
                }
        }
        print_help(-1);
        return 0;
    }
    if (strcmp(argv[1], "--version") == 0) {
        printf("granflow %s\n", GRANFLOW_VERSION_STRING);
        return 0;
    }
    for (c = 0; c < CMD_COUNT; ++c)
        if (strcmp(argv[1], cmd_names[c]) == 0)
            break;
    if (c == CMD_COUNT) {
        usage_error(&o, "unknown command '%s'", argv[1], NULL);
        return EXIT_USAGE;
    }
    o.cmd = c;
    if (!parse_options(argc, argv, 2, &o))
        return EXIT_USAGE;
    if (o.help) {
        print_help(c);
        return 0;
    }
    switch (c) {
    case CMD_LIMITS: return cmd_limits(&o);
    case CMD_HSTOP: return cmd_hstop(&o);
    case CMD_SOLVE: return cmd_solve(&o);
    case CMD_PROFILE: return cmd_profile(&o);
    case CMD_FRICTION: return cmd_friction(&o);
    case CMD_FIT: return cmd_fit(&o);
    default: return EXIT_USAGE;
    }
}
