/* geotypes._accel: the compiled engine of the single-relation hot path.
 *
 * It holds no rule of its own. At import, geotypes._relation hands it, per
 * operation of the rules table, what the table says: the operand classes, the
 * (operand, slot) pairs that must hold equal names, where each name of the
 * result comes from, the kernel and the shapes of the operands' numbers. An
 * Operation object is then installed as the method. A call takes the happy path
 * here (exact classes, equal names, single relations of native float64 numbers):
 * it compares the names, does the small matrix maths on the doubles and builds
 * the result relation. Anything else (a broken constraint, a subclass, a batch,
 * keywords, a result that is not finite) is handed unchanged to the generated
 * Python method, which raises the table's message: messages are written once.
 *
 * Like the Python path, results are not validated (an overflow is an error when
 * the numbers are first read, see _relation._readable) and their numbers are
 * fresh arrays that no caller sees before they are sealed.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <structmember.h>
#include <math.h>
#include <string.h>

#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION
#include <numpy/arrayobject.h>

#define MAX_OPERANDS 3
#define MAX_CONSTRAINTS 16
#define MAX_SLOTS 12

enum {
    K_NONE = -1,
    K_MATMUL_OTHER_SELF,
    K_MATMUL_SELF_OTHER,
    K_TRANSPOSE,
    K_STACK_PAIR,
    K_POWER,
    K_ROTATE_VECTOR,
    K_ROTATE_PAIR,
    K_POSE_TRANSFORM,
    K_POSE_TRANSLATE,
    K_POSE_ROTATE_FRAME,
    K_POSE_ROTATE_REFERENCE,
    K_POSE_INVERSE,
    K_POSE_FROM_PARTS,
    K_POSE_POSITION,
    K_POSE_ORIENTATION,
    K_TWIST_CHANGE_POINT,
    K_WRENCH_CHANGE_POINT,
    K_VELOCITY_CHANGE_POINT,
    K_TORQUE_CHANGE_POINT,
    K_NEGATE,
    K_ADD,
    K_SUBTRACT,
    K_FIRST_HALF,
    K_SECOND_HALF,
    K_COUNT
};

/* The kernel names of the rules table (Operation.kernel), in enum order. */
static const char *const kernel_names[K_COUNT] = {
    "matmul_other_self", "matmul_self_other", "transpose", "stack_pair", "power",
    "rotate_vector", "rotate_pair", "pose_transform", "pose_translate", "pose_rotate_frame",
    "pose_rotate_reference", "pose_inverse", "pose_from_parts", "pose_position",
    "pose_orientation", "twist_change_point", "wrench_change_point", "velocity_change_point",
    "torque_change_point", "negate", "add", "subtract", "first_half", "second_half",
};

/* Slot offsets of Relation._names and CoordRelation._numbers (set by configure). */
/* Whether operations remember their last names (set_memo: the benchmark measures both). */
static int memo_enabled = 1;

static Py_ssize_t names_offset = -1;
static Py_ssize_t numbers_offset = -1;

#define SLOT(obj, offset) (*(PyObject **)((char *)(obj) + (offset)))

typedef struct {
    PyObject_HEAD
    vectorcallfunc vectorcall;
    PyObject *fallback; /* the generated Python method (bound to the class for a class method) */
    PyObject *name;
    PyObject *qualname;
    PyObject *doc;
    PyObject *module;
    PyObject *params; /* the operands' parameter names, for keyword calls */
    int operands;
    PyTypeObject *types[MAX_OPERANDS];
    Py_ssize_t slots[MAX_OPERANDS];    /* the number of names of each operand */
    int size[MAX_OPERANDS];            /* doubles in each operand's numbers (0: no numbers) */
    int ndim[MAX_OPERANDS];
    npy_intp dims[MAX_OPERANDS][2];
    int constraints;
    signed char constraint[MAX_CONSTRAINTS][4]; /* given operand, slot, expected operand, slot */
    PyTypeObject *result_type;
    int result_slots;
    signed char source[MAX_SLOTS][2];           /* operand, slot of each name of the result */
    int share;                                   /* an operand whose names the result shares, or -1 */
    PyObject *memo_in[MAX_OPERANDS];            /* the last operands' names tuples that passed */
    PyObject *memo_out;                          /* and the names tuple of their result */
    int kernel;
    int view;                                    /* the result's numbers are a view of the subject's */
    int out_ndim;                                /* -1: a float; 0: no numbers */
    npy_intp out_dims[2];
} OperationObject;

/* 1 if two names are equal, 0 if not, -1 if they are not both exact str (ask Python).
 * One equality rule on both paths: Python's (the generated method's ``!=``). For exact
 * str it is identity or the same code points, decided here; a str subclass may define
 * ``__eq__`` as it likes (even so that a name is not equal to itself), so its names go
 * to the generated method, identical objects included. */
static inline int
same_name(PyObject *a, PyObject *b)
{
    if (!PyUnicode_CheckExact(a) || !PyUnicode_CheckExact(b)) {
        return -1;
    }
    if (a == b) {
        return 1;
    }
    Py_ssize_t length = PyUnicode_GET_LENGTH(a);
    int kind = PyUnicode_KIND(a);
    if (length != PyUnicode_GET_LENGTH(b) || kind != PyUnicode_KIND(b)) {
        return 0;
    }
    return memcmp(PyUnicode_DATA(a), PyUnicode_DATA(b), (size_t)length * (size_t)kind) == 0;
}

/* Copy the numbers of a single relation into x (row-major); 0 if they are not plain. */
static inline int
load(PyObject *object, const OperationObject *op, int index, double *x)
{
    if (object == NULL || !PyArray_CheckExact(object)) {
        return 0;
    }
    PyArrayObject *array = (PyArrayObject *)object;
    int ndim = op->ndim[index];
    if (PyArray_NDIM(array) != ndim || PyArray_TYPE(array) != NPY_DOUBLE ||
        !PyArray_ISNOTSWAPPED(array)) {
        return 0;
    }
    const npy_intp *dims = PyArray_DIMS(array);
    const npy_intp *strides = PyArray_STRIDES(array);
    const char *data = PyArray_BYTES(array);
    if (ndim == 1) {
        npy_intp n = dims[0], s = strides[0];
        if (n != op->dims[index][0]) {
            return 0;
        }
        if (x == NULL) {
            return 1;
        }
        for (npy_intp i = 0; i < n; i++) {
            memcpy(x + i, data + i * s, sizeof(double));
        }
        return 1;
    }
    npy_intp rows = dims[0], cols = dims[1], s0 = strides[0], s1 = strides[1];
    if (rows != op->dims[index][0] || cols != op->dims[index][1]) {
        return 0;
    }
    if (x == NULL) {
        return 1;
    }
    for (npy_intp i = 0; i < rows; i++) {
        for (npy_intp j = 0; j < cols; j++) {
            memcpy(x + i * cols + j, data + i * s0 + j * s1, sizeof(double));
        }
    }
    return 1;
}

/* C = A B for n x n row-major matrices, each sum from left to right. */
static inline void
matmul(const double *a, const double *b, double *c, int n)
{
    for (int i = 0; i < n; i++) {
        for (int j = 0; j < n; j++) {
            double sum = a[i * n] * b[j];
            for (int k = 1; k < n; k++) {
                sum += a[i * n + k] * b[k * n + j];
            }
            c[i * n + j] = sum;
        }
    }
}

/* out = base (+ or -) a x b, component by component, as the kernels on Python floats. */
static inline void
add_cross(const double *base, const double *a, const double *b, double sign, double *out)
{
    double c0 = a[1] * b[2] - a[2] * b[1];
    double c1 = a[2] * b[0] - a[0] * b[2];
    double c2 = a[0] * b[1] - a[1] * b[0];
    if (sign > 0) {
        out[0] = base[0] + c0, out[1] = base[1] + c1, out[2] = base[2] + c2;
    }
    else {
        out[0] = base[0] - c0, out[1] = base[1] - c1, out[2] = base[2] - c2;
    }
}

/* The kernel of one operation on single relations: x[i] are the operands' numbers. */
static void
run_kernel(const OperationObject *op, double x[MAX_OPERANDS][16], double *out, double *scalar)
{
    const double *a = x[0], *b = x[1], *c = x[2];
    int n = op->size[0];
    switch (op->kernel) {
    case K_MATMUL_OTHER_SELF: /* M_other M */
        matmul(b, a, out, (int)op->dims[0][0]);
        break;
    case K_MATMUL_SELF_OTHER: /* M M_other */
        matmul(a, b, out, (int)op->dims[0][0]);
        break;
    case K_TRANSPOSE:
        for (int i = 0; i < 3; i++) {
            for (int j = 0; j < 3; j++) {
                out[i * 3 + j] = a[j * 3 + i];
            }
        }
        break;
    case K_STACK_PAIR:
        memcpy(out, a, 3 * sizeof(double));
        memcpy(out + 3, b, 3 * sizeof(double));
        break;
    case K_POWER: {
        double sum = a[0] * b[0];
        for (int i = 1; i < 6; i++) {
            sum += a[i] * b[i];
        }
        *scalar = sum;
        break;
    }
    case K_ROTATE_VECTOR: /* R v with (v, R) */
        for (int i = 0; i < 3; i++) {
            out[i] = b[i * 3] * a[0] + b[i * 3 + 1] * a[1] + b[i * 3 + 2] * a[2];
        }
        break;
    case K_ROTATE_PAIR: /* [R u; R w] with ([u; w], R) */
        for (int k = 0; k < 2; k++) {
            for (int i = 0; i < 3; i++) {
                out[k * 3 + i] =
                    a[k * 3] * b[i * 3] + a[k * 3 + 1] * b[i * 3 + 1] + a[k * 3 + 2] * b[i * 3 + 2];
            }
        }
        break;
    case K_POSE_TRANSFORM: /* R p + t with (T, p) */
        for (int i = 0; i < 3; i++) {
            out[i] = (a[i * 4] * b[0] + a[i * 4 + 1] * b[1] + a[i * 4 + 2] * b[2]) + a[i * 4 + 3];
        }
        break;
    case K_POSE_TRANSLATE: /* [R, t + p] */
        memcpy(out, a, 16 * sizeof(double));
        for (int i = 0; i < 3; i++) {
            out[i * 4 + 3] += b[i];
        }
        break;
    case K_POSE_ROTATE_FRAME: /* [R R_arg, t] */
        memcpy(out, a, 16 * sizeof(double));
        for (int i = 0; i < 3; i++) {
            for (int j = 0; j < 3; j++) {
                out[i * 4 + j] =
                    a[i * 4] * b[j] + a[i * 4 + 1] * b[3 + j] + a[i * 4 + 2] * b[6 + j];
            }
        }
        break;
    case K_POSE_ROTATE_REFERENCE: /* [R_arg R, R_arg t] */
        memcpy(out, a, 16 * sizeof(double));
        for (int i = 0; i < 3; i++) {
            for (int j = 0; j < 4; j++) {
                out[i * 4 + j] = b[i * 3] * a[j] + b[i * 3 + 1] * a[4 + j] + b[i * 3 + 2] * a[8 + j];
            }
        }
        break;
    case K_POSE_INVERSE: /* [R^T, -R^T t; 0 1] */
        for (int i = 0; i < 3; i++) {
            for (int j = 0; j < 3; j++) {
                out[i * 4 + j] = a[j * 4 + i];
            }
            out[i * 4 + 3] = -(a[i] * a[3] + a[4 + i] * a[7] + a[8 + i] * a[11]);
        }
        out[12] = 0.0, out[13] = 0.0, out[14] = 0.0, out[15] = 1.0;
        break;
    case K_POSE_FROM_PARTS: /* [R p; 0 1] with (p, R) */
        for (int i = 0; i < 3; i++) {
            out[i * 4] = b[i * 3], out[i * 4 + 1] = b[i * 3 + 1], out[i * 4 + 2] = b[i * 3 + 2];
            out[i * 4 + 3] = a[i];
        }
        out[12] = 0.0, out[13] = 0.0, out[14] = 0.0, out[15] = 1.0;
        break;
    case K_POSE_POSITION:
        out[0] = a[3], out[1] = a[7], out[2] = a[11];
        break;
    case K_POSE_ORIENTATION:
        for (int i = 0; i < 3; i++) {
            memcpy(out + i * 3, a + i * 4, 3 * sizeof(double));
        }
        break;
    case K_TWIST_CHANGE_POINT: /* [v + w x p; w] with ([v; w], p) */
        add_cross(a, a + 3, b, 1.0, out);
        memcpy(out + 3, a + 3, 3 * sizeof(double));
        break;
    case K_WRENCH_CHANGE_POINT: /* [f; t - p x f] with ([f; t], p) */
        memcpy(out, a, 3 * sizeof(double));
        add_cross(a + 3, b, a, -1.0, out + 3);
        break;
    case K_VELOCITY_CHANGE_POINT: /* v + w x p with (v, p, w) */
        add_cross(a, c, b, 1.0, out);
        break;
    case K_TORQUE_CHANGE_POINT: /* t - p x f with (t, p, f) */
        add_cross(a, b, c, -1.0, out);
        break;
    case K_NEGATE:
        for (int i = 0; i < n; i++) {
            out[i] = -a[i];
        }
        break;
    case K_ADD:
        for (int i = 0; i < n; i++) {
            out[i] = a[i] + b[i];
        }
        break;
    case K_SUBTRACT:
        for (int i = 0; i < n; i++) {
            out[i] = a[i] - b[i];
        }
        break;
    case K_FIRST_HALF:
        memcpy(out, a, 3 * sizeof(double));
        break;
    case K_SECOND_HALF:
        memcpy(out, a + 3, 3 * sizeof(double));
        break;
    default:
        break;
    }
}

/* A read-only view of the subject's numbers (as the Python path's ``.T`` and slices are). */
static PyObject *
view_of(const OperationObject *op, PyObject *object)
{
    PyArrayObject *array = (PyArrayObject *)object;
    const npy_intp *strides = PyArray_STRIDES(array);
    npy_intp view_strides[2];
    char *data = PyArray_BYTES(array);
    switch (op->kernel) {
    case K_TRANSPOSE:
        view_strides[0] = strides[1], view_strides[1] = strides[0];
        break;
    case K_POSE_POSITION: /* column 3 of the first three rows */
        view_strides[0] = strides[0], data += 3 * strides[1];
        break;
    case K_POSE_ORIENTATION:
        view_strides[0] = strides[0], view_strides[1] = strides[1];
        break;
    case K_SECOND_HALF:
        data += 3 * strides[0];
        /* fall through */
    default: /* K_FIRST_HALF */
        view_strides[0] = strides[0];
        break;
    }
    PyArray_Descr *descr = PyArray_DESCR(array);
    Py_INCREF(descr);
    PyObject *view = PyArray_NewFromDescr(&PyArray_Type, descr, op->out_ndim,
                                          (npy_intp *)op->out_dims, view_strides, data, 0, NULL);
    if (view == NULL) {
        return NULL;
    }
    Py_INCREF(object);
    if (PyArray_SetBaseObject((PyArrayObject *)view, object) < 0) {
        Py_DECREF(view);
        return NULL;
    }
    return view;
}

/* Release the operands' names and numbers the call holds (owned, see operation_vectorcall). */
static inline void
release(PyObject **held, int count)
{
    for (int i = 0; i < count; i++) {
        Py_XDECREF(held[i]);
    }
}

/* The happy path of one operation. Every object it reads from an operand (its names tuple,
 * its numbers) is held by an owned reference from the moment it is read to the end of the
 * call: an allocation can run the garbage collector, and a gc callback can run any Python
 * code, even one that replaces an operand's names (object.__setattr__ bypasses the
 * relations' immutability) and so frees what a borrowed pointer would still read. The
 * result is then the one of the operands as they were when the call read them. */
static PyObject *
operation_vectorcall(PyObject *callable, PyObject *const *args, size_t nargsf, PyObject *kwnames)
{
    OperationObject *op = (OperationObject *)callable;
    Py_ssize_t nargs = PyVectorcall_NARGS(nargsf);
    PyObject *const *args_in = args;
    PyObject *names[MAX_OPERANDS];
    PyObject *held[2 * MAX_OPERANDS]; /* owned: names[0..n), then the numbers arrays */
    int holding = 0;
    PyObject *result = NULL;
    double x[MAX_OPERANDS][16];
    double out[16];
    double scalar = 0.0;

    PyObject *ordered[MAX_OPERANDS];
    if (kwnames != NULL) { /* operands by keyword: put them in operand order */
        Py_ssize_t keywords = PyTuple_GET_SIZE(kwnames);
        if (nargs + keywords != op->operands) {
            goto fallback;
        }
        for (int i = 0; i < op->operands; i++) {
            ordered[i] = i < nargs ? args[i] : NULL;
        }
        for (Py_ssize_t k = 0; k < keywords; k++) {
            PyObject *key = PyTuple_GET_ITEM(kwnames, k);
            int found = -1;
            for (int i = (int)nargs; i < op->operands && found < 0; i++) {
                if (same_name(key, PyTuple_GET_ITEM(op->params, i)) == 1) {
                    found = i;
                }
            }
            if (found < 0 || ordered[found] != NULL) {
                goto fallback; /* Python raises the TypeError */
            }
            ordered[found] = args[nargs + k];
        }
        args_in = ordered;
    }
    else if (nargs != op->operands) {
        goto fallback;
    }
    for (int i = 0; i < op->operands; i++) {
        if (Py_TYPE(args_in[i]) != op->types[i]) {
            goto fallback;
        }
        names[i] = SLOT(args_in[i], names_offset);
        if (names[i] == NULL || !PyTuple_CheckExact(names[i]) ||
            PyTuple_GET_SIZE(names[i]) != op->slots[i]) {
            goto fallback;
        }
    }
    for (int i = 0; i < op->operands; i++) { /* nothing ran since they were read */
        Py_INCREF(names[i]);
        held[holding++] = names[i];
    }
    /* The verdict and the result's names are a function of the operands' names tuples (immutable,
     * held by the memo so that their identity is not reused): the last ones are remembered. */
    int remembered = memo_enabled && op->memo_out != NULL;
    for (int i = 0; i < op->operands && remembered; i++) {
        remembered = names[i] == op->memo_in[i];
    }
    for (int k = 0; k < op->constraints && !remembered; k++) {
        const signed char *c = op->constraint[k];
        if (same_name(PyTuple_GET_ITEM(names[c[0]], c[1]), PyTuple_GET_ITEM(names[c[2]], c[3])) !=
            1) {
            goto fallback;
        }
    }
    PyObject *subject_numbers = NULL; /* held: the view's base */
    if (op->kernel != K_NONE) {
        for (int i = 0; i < op->operands; i++) {
            PyObject *numbers = SLOT(args_in[i], numbers_offset);
            if (!load(numbers, op, i, op->view ? NULL : x[i])) {
                goto fallback;
            }
            Py_INCREF(numbers);
            held[holding++] = numbers;
            if (i == 0) {
                subject_numbers = numbers;
            }
        }
        if (!op->view) {
            run_kernel(op, x, out, &scalar);
        }
        if (op->out_ndim < 0) {
            if (!isfinite(scalar)) {
                goto fallback; /* Python raises the overflow error */
            }
            result = PyFloat_FromDouble(scalar);
            goto done;
        }
    }

    PyObject *result_names;
    if (remembered) {
        result_names = op->memo_out;
        Py_INCREF(result_names);
    }
    else if (op->share >= 0) {
        result_names = names[op->share];
        Py_INCREF(result_names);
    }
    else {
        result_names = PyTuple_New(op->result_slots); /* may run the collector */
        if (result_names == NULL) {
            goto done;
        }
        for (int k = 0; k < op->result_slots; k++) {
            PyObject *name = PyTuple_GET_ITEM(names[op->source[k][0]], op->source[k][1]);
            Py_INCREF(name);
            PyTuple_SET_ITEM(result_names, k, name);
        }
    }
    if (!remembered) {
        PyObject *old_in[MAX_OPERANDS], *old_out = op->memo_out;
        for (int i = 0; i < op->operands; i++) {
            old_in[i] = op->memo_in[i];
            Py_INCREF(names[i]);
            op->memo_in[i] = names[i];
        }
        Py_INCREF(result_names);
        op->memo_out = result_names;
        for (int i = 0; i < op->operands; i++) { /* may run any code: nothing is borrowed */
            Py_XDECREF(old_in[i]);
        }
        Py_XDECREF(old_out);
    }
    PyObject *numbers = NULL;
    if (op->view) {
        numbers = view_of(op, subject_numbers);
        if (numbers == NULL) {
            Py_DECREF(result_names);
            goto done;
        }
    }
    else if (op->out_ndim > 0) {
        numbers = PyArray_SimpleNew(op->out_ndim, (npy_intp *)op->out_dims, NPY_DOUBLE);
        if (numbers == NULL) {
            Py_DECREF(result_names);
            goto done;
        }
        npy_intp count = op->out_dims[0] * (op->out_ndim == 2 ? op->out_dims[1] : 1);
        memcpy(PyArray_DATA((PyArrayObject *)numbers), out, (size_t)count * sizeof(double));
    }
    PyTypeObject *type = op->result_type;
    result = type->tp_alloc(type, 0);
    if (result == NULL) {
        Py_DECREF(result_names);
        Py_XDECREF(numbers);
        goto done;
    }
    SLOT(result, names_offset) = result_names;
    if (numbers != NULL) {
        SLOT(result, numbers_offset) = numbers;
    }

done:
    release(held, holding);
    return result;

fallback:
    release(held, holding);
    return PyObject_Vectorcall(op->fallback, args, nargsf, kwnames);
}

static void
operation_dealloc(PyObject *self)
{
    OperationObject *op = (OperationObject *)self;
    Py_XDECREF(op->fallback);
    Py_XDECREF(op->name);
    Py_XDECREF(op->qualname);
    Py_XDECREF(op->doc);
    Py_XDECREF(op->module);
    Py_XDECREF(op->params);
    for (int i = 0; i < op->operands; i++) {
        Py_XDECREF(op->types[i]);
        Py_XDECREF(op->memo_in[i]);
    }
    Py_XDECREF(op->memo_out);
    Py_XDECREF(op->result_type);
    Py_TYPE(self)->tp_free(self);
}

/* A method: bound like a function (an instance gives a bound method). */
static PyObject *
method_get(PyObject *self, PyObject *obj, PyObject *type)
{
    if (obj == NULL || obj == Py_None) {
        Py_INCREF(self);
        return self;
    }
    return PyMethod_New(self, obj);
}

/* A class method: the fallback is already bound to the owner, the class is not an operand. */
static PyObject *
classmethod_get(PyObject *self, PyObject *obj, PyObject *type)
{
    Py_INCREF(self);
    return self;
}

static PyObject *
operation_repr(PyObject *self)
{
    return PyUnicode_FromFormat("<geotypes accelerated operation %U>",
                                ((OperationObject *)self)->qualname);
}

/* Pickled by reference, as functions are: the qualified name in geotypes._relations. */
static PyObject *
operation_reduce(PyObject *self, PyObject *unused)
{
    PyObject *qualname = ((OperationObject *)self)->qualname;
    Py_INCREF(qualname);
    return qualname;
}

static PyMethodDef operation_methods[] = {
    {"__reduce__", operation_reduce, METH_NOARGS, NULL},
    {NULL},
};

static PyMemberDef operation_members[] = {
    {"__wrapped__", T_OBJECT, offsetof(OperationObject, fallback), READONLY,
     "The generated Python method: the fallback, and the signature."},
    {"__name__", T_OBJECT, offsetof(OperationObject, name), READONLY, NULL},
    {"__qualname__", T_OBJECT, offsetof(OperationObject, qualname), READONLY, NULL},
    {"__doc__", T_OBJECT, offsetof(OperationObject, doc), READONLY, NULL},
    {"__module__", T_OBJECT, offsetof(OperationObject, module), READONLY, NULL},
    {NULL},
};

static PyTypeObject MethodType = {
    PyVarObject_HEAD_INIT(NULL, 0).tp_name = "geotypes._accel.Method",
    .tp_basicsize = sizeof(OperationObject),
    .tp_dealloc = operation_dealloc,
    .tp_vectorcall_offset = offsetof(OperationObject, vectorcall),
    .tp_call = PyVectorcall_Call,
    .tp_repr = operation_repr,
    .tp_flags = Py_TPFLAGS_DEFAULT | Py_TPFLAGS_HAVE_VECTORCALL | Py_TPFLAGS_METHOD_DESCRIPTOR,
    .tp_members = operation_members,
    .tp_methods = operation_methods,
    .tp_descr_get = method_get,
};

static PyTypeObject ClassMethodType = {
    PyVarObject_HEAD_INIT(NULL, 0).tp_name = "geotypes._accel.ClassMethod",
    .tp_basicsize = sizeof(OperationObject),
    .tp_dealloc = operation_dealloc,
    .tp_vectorcall_offset = offsetof(OperationObject, vectorcall),
    .tp_call = PyVectorcall_Call,
    .tp_repr = operation_repr,
    .tp_flags = Py_TPFLAGS_DEFAULT | Py_TPFLAGS_HAVE_VECTORCALL,
    .tp_members = operation_members,
    .tp_methods = operation_methods,
    .tp_descr_get = classmethod_get,
};

/* The shape of the result of a kernel from its operands' shapes; -2 if they do not fit. */
static int
result_shape(OperationObject *op)
{
#define SHAPE(i, r, c) (op->ndim[i] == ((c) ? 2 : 1) && op->dims[i][0] == (r) && \
                        (!(c) || op->dims[i][1] == (c)))
#define OUT(nd, r, c) (op->out_ndim = (nd), op->out_dims[0] = (r), op->out_dims[1] = (c), 0)
    int n = op->operands;
    switch (op->kernel) {
    case K_NONE:
        return OUT(0, 0, 0);
    case K_MATMUL_OTHER_SELF:
    case K_MATMUL_SELF_OTHER:
        if (n == 2 && (SHAPE(0, 3, 3) || SHAPE(0, 4, 4)) && SHAPE(1, op->dims[0][0], op->dims[0][0]))
            return OUT(2, op->dims[0][0], op->dims[0][0]);
        break;
    case K_TRANSPOSE:
        if (n == 1 && SHAPE(0, 3, 3)) return OUT(2, 3, 3);
        break;
    case K_STACK_PAIR:
        if (n == 2 && SHAPE(0, 3, 0) && SHAPE(1, 3, 0)) return OUT(1, 6, 0);
        break;
    case K_POWER:
        if (n == 2 && SHAPE(0, 6, 0) && SHAPE(1, 6, 0)) return OUT(-1, 0, 0);
        break;
    case K_ROTATE_VECTOR:
        if (n == 2 && SHAPE(0, 3, 0) && SHAPE(1, 3, 3)) return OUT(1, 3, 0);
        break;
    case K_ROTATE_PAIR:
        if (n == 2 && SHAPE(0, 6, 0) && SHAPE(1, 3, 3)) return OUT(1, 6, 0);
        break;
    case K_POSE_TRANSFORM:
        if (n == 2 && SHAPE(0, 4, 4) && SHAPE(1, 3, 0)) return OUT(1, 3, 0);
        break;
    case K_POSE_TRANSLATE:
        if (n == 2 && SHAPE(0, 4, 4) && SHAPE(1, 3, 0)) return OUT(2, 4, 4);
        break;
    case K_POSE_ROTATE_FRAME:
    case K_POSE_ROTATE_REFERENCE:
        if (n == 2 && SHAPE(0, 4, 4) && SHAPE(1, 3, 3)) return OUT(2, 4, 4);
        break;
    case K_POSE_INVERSE:
        if (n == 1 && SHAPE(0, 4, 4)) return OUT(2, 4, 4);
        break;
    case K_POSE_FROM_PARTS:
        if (n == 2 && SHAPE(0, 3, 0) && SHAPE(1, 3, 3)) return OUT(2, 4, 4);
        break;
    case K_POSE_POSITION:
        if (n == 1 && SHAPE(0, 4, 4)) return OUT(1, 3, 0);
        break;
    case K_POSE_ORIENTATION:
        if (n == 1 && SHAPE(0, 4, 4)) return OUT(2, 3, 3);
        break;
    case K_TWIST_CHANGE_POINT:
    case K_WRENCH_CHANGE_POINT:
        if (n == 2 && SHAPE(0, 6, 0) && SHAPE(1, 3, 0)) return OUT(1, 6, 0);
        break;
    case K_VELOCITY_CHANGE_POINT:
    case K_TORQUE_CHANGE_POINT:
        if (n == 3 && SHAPE(0, 3, 0) && SHAPE(1, 3, 0) && SHAPE(2, 3, 0)) return OUT(1, 3, 0);
        break;
    case K_NEGATE:
        if (n == 1 && op->ndim[0] == 1 && op->dims[0][0] <= 16) return OUT(1, op->dims[0][0], 0);
        break;
    case K_ADD:
    case K_SUBTRACT:
        if (n == 2 && op->ndim[0] == 1 && op->dims[0][0] <= 16 &&
            SHAPE(1, op->dims[0][0], 0))
            return OUT(1, op->dims[0][0], 0);
        break;
    case K_FIRST_HALF:
    case K_SECOND_HALF:
        if (n == 1 && SHAPE(0, 6, 0)) return OUT(1, 3, 0);
        break;
    }
    return -2;
#undef SHAPE
#undef OUT
}

static int
small_int(PyObject *value, long low, long high, const char *what)
{
    long number = PyLong_AsLong(value);
    if (number == -1 && PyErr_Occurred()) {
        return -1;
    }
    if (number < low || number > high) {
        PyErr_Format(PyExc_ValueError, "geotypes._accel: %s %ld out of range", what, number);
        return -1;
    }
    return (int)number;
}

PyDoc_STRVAR(operation_doc,
"operation(fallback, is_classmethod, name, qualname, doc, types, params, slots, shapes,\n"
"          constraints, result_type, sources, share, kernel)\n"
"--\n\n"
"The compiled method of one row of the rules table. ``types``: the operand classes in\n"
"operand order; ``params``: their parameter names (keyword calls); ``slots``: how many\n"
"names each has; ``shapes``: the shape of each one's\n"
"numbers (None: no numbers); ``constraints``: (given operand, slot, expected operand, slot)\n"
"index quadruples; ``sources``: (operand, slot) of each name of the result; ``share``: the\n"
"operand whose names tuple the result shares, or -1; ``kernel``: a name of KERNELS or None.");

static PyObject *
make_operation(PyObject *module, PyObject *args)
{
    PyObject *fallback, *name, *qualname, *doc, *types, *params, *slots, *shapes, *constraints;
    PyObject *result_type, *sources, *kernel;
    int is_classmethod, share;
    if (!PyArg_ParseTuple(args, "OpUUOO!O!O!O!O!O!O!iO", &fallback, &is_classmethod, &name,
                          &qualname, &doc, &PyTuple_Type, &types, &PyTuple_Type, &params,
                          &PyTuple_Type, &slots,
                          &PyTuple_Type, &shapes, &PyTuple_Type, &constraints, &PyType_Type,
                          &result_type, &PyTuple_Type, &sources, &share, &kernel)) {
        return NULL;
    }
    if (names_offset < 0) {
        PyErr_SetString(PyExc_RuntimeError, "geotypes._accel: configure() first");
        return NULL;
    }
    Py_ssize_t operands = PyTuple_GET_SIZE(types);
    if (operands < 1 || operands > MAX_OPERANDS || PyTuple_GET_SIZE(slots) != operands ||
        PyTuple_GET_SIZE(params) != operands ||
        PyTuple_GET_SIZE(shapes) != operands || PyTuple_GET_SIZE(constraints) > MAX_CONSTRAINTS ||
        PyTuple_GET_SIZE(sources) > MAX_SLOTS || share < -1 || share >= operands) {
        PyErr_SetString(PyExc_ValueError, "geotypes._accel: operation out of bounds");
        return NULL;
    }
    OperationObject *op =
        PyObject_New(OperationObject, is_classmethod ? &ClassMethodType : &MethodType);
    if (op == NULL) {
        return NULL;
    }
    op->vectorcall = operation_vectorcall;
    op->operands = 0;
    op->result_type = NULL;
    op->memo_out = NULL;
    for (int i = 0; i < MAX_OPERANDS; i++) {
        op->memo_in[i] = NULL;
    }
    Py_INCREF(fallback), op->fallback = fallback;
    Py_INCREF(name), op->name = name;
    Py_INCREF(qualname), op->qualname = qualname;
    Py_INCREF(doc), op->doc = doc;
    Py_INCREF(params), op->params = params;
    op->module = PyUnicode_FromString("geotypes._relations");
    if (op->module == NULL) {
        goto error;
    }
    for (Py_ssize_t i = 0; i < operands; i++) {
        PyObject *type = PyTuple_GET_ITEM(types, i);
        if (!PyType_Check(type)) {
            PyErr_SetString(PyExc_TypeError, "geotypes._accel: operand types must be classes");
            goto error;
        }
        Py_INCREF(type);
        op->types[i] = (PyTypeObject *)type;
        op->operands = (int)i + 1;
        op->slots[i] = small_int(PyTuple_GET_ITEM(slots, i), 1, MAX_SLOTS, "slot count");
        if (op->slots[i] < 0) {
            goto error;
        }
        PyObject *shape = PyTuple_GET_ITEM(shapes, i);
        op->ndim[i] = 0, op->size[i] = 0, op->dims[i][0] = op->dims[i][1] = 0;
        if (shape != Py_None) {
            if (!PyTuple_Check(shape) || PyTuple_GET_SIZE(shape) < 1 ||
                PyTuple_GET_SIZE(shape) > 2) {
                PyErr_SetString(PyExc_ValueError, "geotypes._accel: a shape has 1 or 2 axes");
                goto error;
            }
            op->ndim[i] = (int)PyTuple_GET_SIZE(shape);
            op->size[i] = 1;
            for (int d = 0; d < op->ndim[i]; d++) {
                int extent = small_int(PyTuple_GET_ITEM(shape, d), 1, 4 * 4, "axis");
                if (extent < 0) {
                    goto error;
                }
                op->dims[i][d] = extent;
                op->size[i] *= extent;
            }
            if (op->size[i] > 16) {
                PyErr_SetString(PyExc_ValueError, "geotypes._accel: numbers too large");
                goto error;
            }
        }
    }
    op->constraints = (int)PyTuple_GET_SIZE(constraints);
    for (int k = 0; k < op->constraints; k++) {
        PyObject *item = PyTuple_GET_ITEM(constraints, k);
        if (!PyTuple_Check(item) || PyTuple_GET_SIZE(item) != 4) {
            PyErr_SetString(PyExc_ValueError, "geotypes._accel: a constraint is 4 indexes");
            goto error;
        }
        for (int part = 0; part < 4; part += 2) {
            int operand = small_int(PyTuple_GET_ITEM(item, part), 0, operands - 1, "operand");
            if (operand < 0) goto error;
            int slot = small_int(PyTuple_GET_ITEM(item, part + 1), 0, op->slots[operand] - 1,
                                 "slot");
            if (slot < 0) goto error;
            op->constraint[k][part] = (signed char)operand;
            op->constraint[k][part + 1] = (signed char)slot;
        }
    }
    op->result_slots = (int)PyTuple_GET_SIZE(sources);
    for (int k = 0; k < op->result_slots; k++) {
        PyObject *item = PyTuple_GET_ITEM(sources, k);
        if (!PyTuple_Check(item) || PyTuple_GET_SIZE(item) != 2) {
            PyErr_SetString(PyExc_ValueError, "geotypes._accel: a source is 2 indexes");
            goto error;
        }
        int operand = small_int(PyTuple_GET_ITEM(item, 0), 0, operands - 1, "operand");
        if (operand < 0) goto error;
        int slot = small_int(PyTuple_GET_ITEM(item, 1), 0, op->slots[operand] - 1, "slot");
        if (slot < 0) goto error;
        op->source[k][0] = (signed char)operand;
        op->source[k][1] = (signed char)slot;
    }
    op->share = share;
    if (share >= 0 && op->slots[share] != op->result_slots) {
        PyErr_SetString(PyExc_ValueError, "geotypes._accel: shared names of another length");
        goto error;
    }
    Py_INCREF(result_type);
    op->result_type = (PyTypeObject *)result_type;
    op->kernel = K_NONE;
    if (kernel != Py_None) {
        op->kernel = K_COUNT;
        for (int k = 0; k < K_COUNT; k++) {
            if (PyUnicode_Check(kernel) && PyUnicode_CompareWithASCIIString(kernel,
                                                                           kernel_names[k]) == 0) {
                op->kernel = k;
            }
        }
        if (op->kernel == K_COUNT) {
            PyErr_Format(PyExc_ValueError, "geotypes._accel: no kernel %R", kernel);
            goto error;
        }
    }
    op->view = op->kernel == K_TRANSPOSE || op->kernel == K_POSE_POSITION ||
               op->kernel == K_POSE_ORIENTATION || op->kernel == K_FIRST_HALF ||
               op->kernel == K_SECOND_HALF;
    if (result_shape(op) == -2) {
        PyErr_Format(PyExc_ValueError, "geotypes._accel: %U: the shapes do not fit kernel %R",
                     qualname, kernel);
        goto error;
    }
    return (PyObject *)op;

error:
    Py_DECREF(op);
    return NULL;
}

static Py_ssize_t
member_offset(PyObject *descriptor)
{
    if (!Py_IS_TYPE(descriptor, &PyMemberDescr_Type)) {
        PyErr_SetString(PyExc_TypeError, "geotypes._accel: a __slots__ member is needed");
        return -1;
    }
    PyMemberDef *member = ((PyMemberDescrObject *)descriptor)->d_member;
    if (member->type != T_OBJECT_EX) {
        PyErr_SetString(PyExc_TypeError, "geotypes._accel: an object slot is needed");
        return -1;
    }
    return member->offset;
}

static PyObject *
configure(PyObject *module, PyObject *args)
{
    PyObject *names, *numbers;
    if (!PyArg_ParseTuple(args, "OO", &names, &numbers)) {
        return NULL;
    }
    Py_ssize_t first = member_offset(names);
    if (first < 0) return NULL;
    Py_ssize_t second = member_offset(numbers);
    if (second < 0) return NULL;
    names_offset = first;
    numbers_offset = second;
    Py_RETURN_NONE;
}

static PyObject *
set_memo(PyObject *module, PyObject *enabled)
{
    int flag = PyObject_IsTrue(enabled);
    if (flag < 0) {
        return NULL;
    }
    PyObject *previous = memo_enabled ? Py_True : Py_False;
    memo_enabled = flag;
    Py_INCREF(previous);
    return previous;
}

/* ------------------------------------------------------------------------
 * One stamp of a series (the temporal graph's single-stamp query, _series.py).
 *
 * series_at(stamps, numbers, t, law, max_gap, cls, names) locates the integer stamp t
 * among the series' strictly increasing int64 stamps and interpolates the two
 * neighbouring samples by the law (the same formulas as _series.interpolate, from the
 * samples rather than its precomputed rows), then builds the relation of class cls and
 * names as the graph's trusted constructor does (_time._relation_of). Anything off the
 * happy path returns None, and the Python path answers or refuses: a stamp the series
 * cannot answer (extrapolation, gap, empty, "none" between samples), arrays that are not
 * plain, a stamp span over 2^53 ns (where a double would round the fraction).
 * ------------------------------------------------------------------------ */

enum { LAW_POSE_MIXED, LAW_POSE_SCREW, LAW_ORIENTATION, LAW_LINEAR, LAW_HOLD, LAW_NONE };

/* out = A^T B for row-major 3x3 A and B (the relative rotation R0^T R1 of two samples). */
static void
transpose_times(const double *a, const double *b, double *out)
{
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) {
            double sum = a[i] * b[j];
            for (int m = 1; m < 3; m++) sum += a[3 * m + i] * b[3 * m + j];
            out[3 * i + j] = sum;
        }
    }
}

/* The rotation vector of a rotation matrix, angle in [0, pi] (_conventions'
 * rotation_vector_from_matrix: Shepperd's quaternion, w >= 0, then 2 atan2). */
static void
log_so3(const double *r, double *out)
{
    double r00 = r[0], r11 = r[4], r22 = r[8];
    double trace = r00 + r11 + r22;
    double q[4];
    int choice = 0;
    double best = trace;
    if (r00 > best) choice = 1, best = r00;
    if (r11 > best) choice = 2, best = r11;
    if (r22 > best) choice = 3, best = r22;
    switch (choice) {
    case 0:
        q[0] = 1 + trace, q[1] = r[7] - r[5], q[2] = r[2] - r[6], q[3] = r[3] - r[1];
        break;
    case 1:
        q[0] = r[7] - r[5], q[1] = 1 + r00 - r11 - r22, q[2] = r[1] + r[3], q[3] = r[2] + r[6];
        break;
    case 2:
        q[0] = r[2] - r[6], q[1] = r[1] + r[3], q[2] = 1 - r00 + r11 - r22, q[3] = r[5] + r[7];
        break;
    default:
        q[0] = r[3] - r[1], q[1] = r[2] + r[6], q[2] = r[5] + r[7], q[3] = 1 - r00 - r11 + r22;
        break;
    }
    double length = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    for (int i = 0; i < 4; i++) q[i] /= length;
    if (q[0] < 0) {
        for (int i = 0; i < 4; i++) q[i] = -q[i];
    }
    double peak = fabs(q[1]);
    if (fabs(q[2]) > peak) peak = fabs(q[2]);
    if (fabs(q[3]) > peak) peak = fabs(q[3]);
    if (!(peak > 0.0)) peak = 1.0;
    double u0 = q[1] / peak, u1 = q[2] / peak, u2 = q[3] / peak;
    double norm = sqrt(u0 * u0 + u1 * u1 + u2 * u2) * peak;
    double angle = 2.0 * atan2(norm, q[0]);
    double scale;
    if (angle < 1e-3) {
        double a2 = angle * angle;
        scale = 2.0 + a2 / 12.0 + 7.0 * (a2 * a2) / 2880.0;
    }
    else {
        scale = angle / norm;
    }
    out[0] = scale * q[1], out[1] = scale * q[2], out[2] = scale * q[3];
}

static inline void
cross3(const double *a, const double *b, double *out)
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

/* alpha = sin(s theta) / theta, beta = (1 - cos(s theta)) / theta^2,
 * gamma = (s theta - sin(s theta)) / theta^3, stable for small angles (_coefficients_one). */
static void
coefficients(double s, double theta, double *alpha, double *beta, double *gamma)
{
    double x = s * theta;
    if (fabs(x) < 1e-2) {
        double x2 = x * x;
        *alpha = s * (1.0 - x2 / 6.0 + x2 * x2 / 120.0);
        *beta = 0.5 * s * s * (1.0 - x2 / 12.0 + x2 * x2 / 360.0);
        *gamma = s * s * s * (1.0 / 6.0 - x2 / 120.0 + x2 * x2 / 5040.0);
        return;
    }
    double sine = sin(x), half = sin(x / 2.0);
    *alpha = sine / theta;
    *beta = 2.0 * half * half / (theta * theta);
    *gamma = (x - sine) / (theta * theta * theta);
}

/* R0 exp(s [phi]) (and, for the screw, the position term R0 J(s) s rho): 9 (+3) numbers. */
static void
interpolate_rotation(const double *r0, const double *phi, double s, double *r, double *coeff,
                     double *m1, double *m2)
{
    double k[9] = {0.0, -phi[2], phi[1], phi[2], 0.0, -phi[0], -phi[1], phi[0], 0.0};
    matmul(r0, k, m1, 3);
    matmul(m1, k, m2, 3);
    double theta = sqrt(phi[0] * phi[0] + phi[1] * phi[1] + phi[2] * phi[2]);
    coefficients(s, theta, &coeff[0], &coeff[1], &coeff[2]);
    for (int i = 0; i < 9; i++) {
        r[i] = r0[i] + coeff[0] * m1[i] + coeff[1] * m2[i];
    }
}

static void
interpolate_pose(const double *x0, const double *x1, double s, int screw, double *out)
{
    double r0[9], r1[9], rel[9], phi[3], d[3], r[9], coeff[3], m1[9], m2[9], p[3];
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) {
            r0[3 * i + j] = x0[4 * i + j], r1[3 * i + j] = x1[4 * i + j];
        }
        d[i] = x1[4 * i + 3] - x0[4 * i + 3];
    }
    transpose_times(r0, r1, rel);
    log_so3(rel, phi);
    interpolate_rotation(r0, phi, s, r, coeff, m1, m2);
    if (screw) { /* rho = J^-1 R0^T (p1 - p0) (_series.log_se3) */
        double local[3], c1[3], c2[3], rho[3];
        for (int i = 0; i < 3; i++) {
            local[i] = r0[i] * d[0] + r0[3 + i] * d[1] + r0[6 + i] * d[2];
        }
        double angle2 = phi[0] * phi[0] + phi[1] * phi[1] + phi[2] * phi[2];
        double angle = sqrt(angle2), half = angle / 2.0, c;
        if (angle < 1e-2) {
            c = 1.0 / 12.0 + angle2 / 720.0 + angle2 * angle2 / 30240.0;
        }
        else {
            c = (1.0 - half * cos(half) / sin(half)) / angle2;
        }
        cross3(phi, local, c1);
        cross3(phi, c1, c2);
        for (int i = 0; i < 3; i++) rho[i] = local[i] - 0.5 * c1[i] + c * c2[i];
        for (int i = 0; i < 3; i++) {
            double a = r0[3 * i] * rho[0] + r0[3 * i + 1] * rho[1] + r0[3 * i + 2] * rho[2];
            double b = m1[3 * i] * rho[0] + m1[3 * i + 1] * rho[1] + m1[3 * i + 2] * rho[2];
            double g = m2[3 * i] * rho[0] + m2[3 * i + 1] * rho[1] + m2[3 * i + 2] * rho[2];
            p[i] = x0[4 * i + 3] + s * a + coeff[1] * b + coeff[2] * g;
        }
    }
    else {
        for (int i = 0; i < 3; i++) p[i] = x0[4 * i + 3] + s * d[i];
    }
    for (int i = 0; i < 3; i++) {
        out[4 * i] = r[3 * i], out[4 * i + 1] = r[3 * i + 1], out[4 * i + 2] = r[3 * i + 2];
        out[4 * i + 3] = p[i];
    }
    out[12] = 0.0, out[13] = 0.0, out[14] = 0.0, out[15] = 1.0;
}

static PyObject *
series_at(PyObject *module, PyObject *const *args, Py_ssize_t nargs)
{
    if (nargs != 7) {
        PyErr_SetString(PyExc_TypeError, "series_at takes 7 arguments");
        return NULL;
    }
    PyObject *stamps_obj = args[0], *numbers_obj = args[1], *t_obj = args[2];
    PyObject *cls = args[5], *names = args[6];
    if (!PyArray_CheckExact(stamps_obj) || !PyArray_CheckExact(numbers_obj) ||
        !PyLong_CheckExact(t_obj) || !PyLong_CheckExact(args[3]) || !PyType_Check(cls) ||
        !PyTuple_CheckExact(names)) {
        Py_RETURN_NONE;
    }
    PyArrayObject *stamps = (PyArrayObject *)stamps_obj, *numbers = (PyArrayObject *)numbers_obj;
    if (PyArray_NDIM(stamps) != 1 || PyArray_TYPE(stamps) != NPY_INT64 ||
        !PyArray_ISNOTSWAPPED(stamps) || PyArray_TYPE(numbers) != NPY_DOUBLE ||
        !PyArray_ISNOTSWAPPED(numbers) || !PyArray_IS_C_CONTIGUOUS(numbers) ||
        PyArray_NDIM(numbers) < 1 || PyArray_NDIM(numbers) > 3) {
        Py_RETURN_NONE;
    }
    npy_intp n = PyArray_DIM(stamps, 0);
    if (n == 0 || PyArray_DIM(numbers, 0) != n) {
        Py_RETURN_NONE;
    }
    int overflow = 0;
    long long t = PyLong_AsLongLongAndOverflow(t_obj, &overflow);
    if (overflow || (t == -1 && PyErr_Occurred())) {
        PyErr_Clear();
        Py_RETURN_NONE;
    }
    long law = PyLong_AsLong(args[3]);
    int has_gap = args[4] != Py_None;
    long long max_gap = 0;
    if (has_gap) {
        if (!PyLong_CheckExact(args[4])) Py_RETURN_NONE;
        max_gap = PyLong_AsLongLongAndOverflow(args[4], &overflow);
        if (overflow || (max_gap == -1 && PyErr_Occurred())) {
            PyErr_Clear();
            Py_RETURN_NONE;
        }
    }
    const char *sdata = PyArray_BYTES(stamps);
    npy_intp stride = PyArray_STRIDE(stamps, 0);
#define STAMP(i) (*(const npy_int64 *)(sdata + (i) * stride))
    /* k: the last sample at or before t */
    npy_intp lo = 0, hi = n; /* the first stamp > t is in [lo, hi] */
    while (lo < hi) {
        npy_intp mid = lo + (hi - lo) / 2;
        if (STAMP(mid) <= t) lo = mid + 1;
        else hi = mid;
    }
    npy_intp k = lo - 1;
    if (k < 0) Py_RETURN_NONE; /* the past */
    long long before = STAMP(k);
    double s = 0.0;
    if (before != t) {
        if (k == n - 1) { /* the future: only a declared hold */
            if (law != LAW_HOLD || !has_gap || t - before > max_gap) Py_RETURN_NONE;
        }
        else {
            long long after = STAMP(k + 1), span;
            if (law == LAW_NONE || __builtin_sub_overflow(after, before, &span) ||
                span > (1LL << 53) || (has_gap && span > max_gap)) {
                Py_RETURN_NONE;
            }
            if (law != LAW_HOLD) s = (double)(t - before) / (double)span;
        }
    }
#undef STAMP
    int ndim = PyArray_NDIM(numbers);
    npy_intp *dims = PyArray_DIMS(numbers);
    npy_intp size = 1;
    for (int i = 1; i < ndim; i++) size *= dims[i];
    if ((law == LAW_POSE_MIXED || law == LAW_POSE_SCREW) &&
        (ndim != 3 || dims[1] != 4 || dims[2] != 4)) {
        Py_RETURN_NONE;
    }
    if (law == LAW_ORIENTATION && (ndim != 3 || dims[1] != 3 || dims[2] != 3)) {
        Py_RETURN_NONE;
    }
    if (law < LAW_POSE_MIXED || law > LAW_NONE) Py_RETURN_NONE;
    PyObject *out = PyArray_SimpleNew(ndim - 1, dims + 1, NPY_DOUBLE);
    if (out == NULL) return NULL;
    double *o = (double *)PyArray_DATA((PyArrayObject *)out);
    const double *x0 = (const double *)PyArray_DATA(numbers) + k * size;
    if (s == 0.0) {
        memcpy(o, x0, (size_t)size * sizeof(double));
    }
    else {
        const double *x1 = x0 + size;
        switch (law) {
        case LAW_POSE_MIXED:
        case LAW_POSE_SCREW:
            interpolate_pose(x0, x1, s, law == LAW_POSE_SCREW, o);
            break;
        case LAW_ORIENTATION: {
            double rel[9], phi[3], coeff[3], m1[9], m2[9];
            transpose_times(x0, x1, rel);
            log_so3(rel, phi);
            interpolate_rotation(x0, phi, s, o, coeff, m1, m2);
            break;
        }
        default: /* LAW_LINEAR */
            for (npy_intp i = 0; i < size; i++) o[i] = x0[i] + s * (x1[i] - x0[i]);
            break;
        }
    }
    for (npy_intp i = 0; i < size; i++) {
        if (!isfinite(o[i])) { /* the Python path says what overflowed */
            Py_DECREF(out);
            Py_RETURN_NONE;
        }
    }
    if (names_offset < 0 || numbers_offset < 0) {
        Py_DECREF(out);
        Py_RETURN_NONE;
    }
    PyTypeObject *type = (PyTypeObject *)cls;
    PyObject *result = type->tp_alloc(type, 0);
    if (result == NULL) {
        Py_DECREF(out);
        return NULL;
    }
    Py_INCREF(names);
    SLOT(result, names_offset) = names;
    SLOT(result, numbers_offset) = out;
    return result;
}

/* Copy a plain 4x4 float64 array into x (row-major); 0 if it is not one. */
static int
load_pose(PyObject *object, double *x)
{
    if (!PyArray_CheckExact(object)) {
        return 0;
    }
    PyArrayObject *array = (PyArrayObject *)object;
    if (PyArray_NDIM(array) != 2 || PyArray_TYPE(array) != NPY_DOUBLE ||
        !PyArray_ISNOTSWAPPED(array) || PyArray_DIM(array, 0) != 4 || PyArray_DIM(array, 1) != 4) {
        return 0;
    }
    const npy_intp s0 = PyArray_STRIDE(array, 0), s1 = PyArray_STRIDE(array, 1);
    const char *data = PyArray_BYTES(array);
    for (int i = 0; i < 4; i++) {
        for (int j = 0; j < 4; j++) {
            memcpy(x + i * 4 + j, data + i * s0 + j * s1, sizeof(double));
        }
    }
    return 1;
}

/* fold_poses(numbers, inverted): R_0 = N_0, R_k = N_k R_(k-1), with N_k the k-th 4x4
 * pose (or its inverse [R^T, -R^T t; 0 1] where inverted[k]): the kernels of a chain of
 * compose (and inverse) calls on single poses, in the same order. None if one is not a
 * plain 4x4 float64 array or the result is not finite: Python then runs the kernels. */
static PyObject *
fold_poses(PyObject *module, PyObject *args)
{
    PyObject *numbers, *inverted;
    if (!PyArg_ParseTuple(args, "O!O!", &PyList_Type, &numbers, &PyTuple_Type, &inverted)) {
        return NULL;
    }
    Py_ssize_t n = PyList_GET_SIZE(numbers);
    if (n == 0 || PyTuple_GET_SIZE(inverted) != n) {
        PyErr_SetString(PyExc_ValueError, "fold_poses: one inverted flag per pose, at least one");
        return NULL;
    }
    double running[16], given[16], flipped[16], next[16];
    for (Py_ssize_t k = 0; k < n; k++) {
        if (!load_pose(PyList_GET_ITEM(numbers, k), given)) {
            Py_RETURN_NONE;
        }
        const double *m = given;
        int flip = PyObject_IsTrue(PyTuple_GET_ITEM(inverted, k));
        if (flip < 0) {
            return NULL;
        }
        if (flip) {
            const double *a = given;
            for (int i = 0; i < 3; i++) {
                for (int j = 0; j < 3; j++) {
                    flipped[i * 4 + j] = a[j * 4 + i];
                }
                flipped[i * 4 + 3] = -(a[i] * a[3] + a[4 + i] * a[7] + a[8 + i] * a[11]);
            }
            flipped[12] = 0.0, flipped[13] = 0.0, flipped[14] = 0.0, flipped[15] = 1.0;
            m = flipped;
        }
        if (k == 0) {
            memcpy(running, m, sizeof(running));
        }
        else {
            matmul(m, running, next, 4); /* M_other M, as K_MATMUL_OTHER_SELF */
            memcpy(running, next, sizeof(running));
        }
    }
    for (int i = 0; i < 16; i++) {
        if (!isfinite(running[i])) {
            Py_RETURN_NONE;
        }
    }
    npy_intp dims[2] = {4, 4};
    PyObject *out = PyArray_SimpleNew(2, dims, NPY_DOUBLE);
    if (out == NULL) {
        return NULL;
    }
    memcpy(PyArray_DATA((PyArrayObject *)out), running, sizeof(running));
    return out;
}

static PyMethodDef module_methods[] = {
    {"fold_poses", fold_poses, METH_VARARGS,
     "fold_poses(numbers, inverted, /)\n--\n\n"
     "The numbers of a chain of compose calls on single 4x4 poses (each inverted where\n"
     "inverted says), left to right: N_k ... N_1 N_0; None if one is not a plain 4x4\n"
     "float64 array or the result is not finite."},
    {"set_memo", set_memo, METH_O,
     "set_memo(enabled, /)\n--\n\n"
     "Whether operations reuse the verdict and result names of their last operands' names\n"
     "(default True); returns the previous setting. For measuring what the memo saves."},
    {"operation", make_operation, METH_VARARGS, operation_doc},
    {"series_at", (PyCFunction)(void (*)(void))series_at, METH_FASTCALL,
     "series_at(stamps, numbers, t, law, max_gap, cls, names, /)\n--\n\n"
     "One stamp of a series, interpolated by its law (a code of _series.LAW_CODES), as a\n"
     "relation of cls and names; None when the Python path must answer or refuse."},
    {"configure", configure, METH_VARARGS,
     "configure(names_slot, numbers_slot)\n--\n\n"
     "The member descriptors of Relation._names and CoordRelation._numbers."},
    {NULL},
};

static struct PyModuleDef module_def = {
    PyModuleDef_HEAD_INIT,
    .m_name = "geotypes._accel",
    .m_doc = "The compiled engine of the single-relation operations (see _relation.py).",
    .m_size = -1,
    .m_methods = module_methods,
};

PyMODINIT_FUNC
PyInit__accel(void)
{
    import_array();
    if (PyType_Ready(&MethodType) < 0 || PyType_Ready(&ClassMethodType) < 0) {
        return NULL;
    }
    PyObject *module = PyModule_Create(&module_def);
    if (module == NULL) {
        return NULL;
    }
    PyObject *kernels = PyTuple_New(K_COUNT);
    if (kernels == NULL) {
        Py_DECREF(module);
        return NULL;
    }
    for (int k = 0; k < K_COUNT; k++) {
        PyObject *name = PyUnicode_FromString(kernel_names[k]);
        if (name == NULL) {
            Py_DECREF(kernels);
            Py_DECREF(module);
            return NULL;
        }
        PyTuple_SET_ITEM(kernels, k, name);
    }
    if (PyModule_AddObject(module, "KERNELS", kernels) < 0) {
        Py_DECREF(kernels);
        Py_DECREF(module);
        return NULL;
    }
    return module;
}
